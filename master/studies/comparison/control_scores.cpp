#include "master/studies/comparison/control_scores.hpp"

#include "core/signal/metrics.hpp"

namespace avcosim::master::comparison {

ControlScores scoreAgainstOpen(const RunRecord& open, const RunRecord& closed, const Window& window,
                               double sampleRate) {
    ControlScores s;
    s.residualVarOpen = signal::variance(inWindow(open.am2, window, sampleRate));
    s.residualVarClosed = signal::variance(inWindow(closed.am2, window, sampleRate));
    s.attenuationDb = signal::attenuationDb(s.residualVarOpen, s.residualVarClosed);
    s.commandRms = signal::rms(inWindow(closed.u, window, sampleRate));
    s.forceRms = signal::rms(inWindow(closed.fs, window, sampleRate));
    return s;
}

}  // namespace avcosim::master::comparison
