// `avcosim study robust`: chapter 4 of the reference study (Annex A) designed, analysed and
// co-simulated through the packed units; writes results/robust/.
#pragma once

#include <filesystem>

namespace avcosim::master {

void runRobustStudy(const std::filesystem::path& folder);

}  // namespace avcosim::master
