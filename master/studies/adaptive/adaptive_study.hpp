// Study "adaptive" (issue 4, items 4-6): feedforward FxLMS, feedback FxLMS and RLS feedforward
// with feedback-coupling compensation, each run open loop for the first half and closed for the
// second, against the continuous plant (co-simulation of the packed units) and against FIR models
// of the paths (the loop the study simulated, computed directly), beside the best fixed filter.
#pragma once

#include <filesystem>

namespace avcosim::master::adaptive_study {

void runAdaptiveStudy(const std::filesystem::path& folder);

}  // namespace avcosim::master::adaptive_study
