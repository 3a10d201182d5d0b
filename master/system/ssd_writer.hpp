// Writes a SystemDescription as an SSP 1.0 .ssd file that readSystemDescription (and other SSP
// tools) read back.
#pragma once

#include "master/system/system_description.hpp"

#include <filesystem>

namespace avcosim::master {

// Component sources are written as given; throws SsdError when the file cannot be written.
void writeSystemDescription(const SystemDescription& system, const std::filesystem::path& ssdFile);

}  // namespace avcosim::master
