// Study "comparison" (thesis ch. 6): the best robust controller (H-infinity design for the
// wide-band plant, LtiController.fmu) against the best adaptive one (RLS feedforward with
// feedback-coupling compensation, RlsFeedforwardController.fmu) on the one plant, the
// adaptive-study ThreeCartPlant.fmu at 1600 Hz, under a periodic (12-tone multisine) and a
// non-periodic (coloured noise) disturbance: residual variance open vs closed, attenuation, Welch
// PSD, control effort and compute time per sample, with a verdict beside the study's conclusion.
#pragma once

#include <filesystem>

namespace avcosim::master::comparison {

void runComparisonStudy(const std::filesystem::path& folder);

}  // namespace avcosim::master::comparison
