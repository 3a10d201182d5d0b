// Study "identification" (issue 4, item 3): the four paths of the adaptive-study plant, each
// identified by co-simulating the plant unit with the NlmsIdentifier unit (white noise, 30 000
// samples at 1600 Hz, lengths 500, 800, 1000), against the true responses of the plant model.
#pragma once

#include <filesystem>

namespace avcosim::master::identification_study {

void runIdentificationStudy(const std::filesystem::path& folder);

}  // namespace avcosim::master::identification_study
