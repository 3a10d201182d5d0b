// Scores of a closed-loop run against the open-loop run with the same disturbance and sensor noise,
// over one steady-state window: residual variance of am2 both ways, attenuation, control effort.
#pragma once

#include "master/studies/common/series_window.hpp"
#include "master/studies/comparison/comparison_run.hpp"

namespace avcosim::master::comparison {

struct ControlScores {
    double residualVarOpen = 0.0, residualVarClosed = 0.0;  // (m/s^2)^2
    double attenuationDb = 0.0;  // 10 log10(open / closed)
    double commandRms = 0.0;     // RMS of the actuator command u
    double forceRms = 0.0;       // RMS of the actuator force fs (N)
};

ControlScores scoreAgainstOpen(const RunRecord& open, const RunRecord& closed, const Window& window,
                               double sampleRate);

}  // namespace avcosim::master::comparison
