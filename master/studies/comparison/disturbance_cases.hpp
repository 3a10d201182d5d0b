// The two disturbances of the final comparison (thesis ch. 6), both a force on cart 1 made by the
// DisturbanceSource unit, with the same force RMS so that neither is favoured by its level:
//  - periodic: twelve tones in 5-150 Hz, frequencies, amplitudes (0.1-0.6 N, the range of Annex
//    C3) and phases drawn from a seed, as ch. 6 describes its mixture of periodic sources;
//  - non-periodic: white noise through the study's colouring 8/(s+10), the white std chosen so
//    that the force RMS equals the multisine's.
#pragma once

#include "core/signal/multisine.hpp"
#include "master/system/system_description.hpp"

#include <cstdint>
#include <string>

namespace avcosim::master::comparison {

struct DisturbanceCase {
    std::string key;    // "periodic", "non_periodic" (file and metric prefix)
    std::string title;
    bool periodic = false;
    SsdComponent source;  // the DisturbanceSource unit named "disturbance", output d
    double forceRms = 0.0;  // N, of the stationary force
    std::string description;  // one sentence for the report
};

// Twelve tones drawn from the seed (the frequencies, amplitudes and phases each from their own
// stream). Throws as Multisine::validate.
signal::Multisine periodicTones(std::uint64_t seed);

// The white-noise std (held over each step h) whose coloured output has the given RMS.
double whiteStdForColouredRms(double rms, double h);

DisturbanceCase periodicDisturbance(std::uint64_t seed);
// seed: of the white noise; forceRms: the RMS to match; h: the communication step.
DisturbanceCase nonPeriodicDisturbance(std::uint64_t seed, double forceRms, double h);

}  // namespace avcosim::master::comparison
