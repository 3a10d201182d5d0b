// Reads an SSP 1.0 .ssd file into a SystemDescription.
#pragma once

#include "master/system/system_description.hpp"

#include <filesystem>

namespace avcosim::master {

// Element names are matched by their local part (after the namespace prefix), so files using
// other prefixes for the SSP namespaces read the same. Throws SsdError naming the file, the
// line and what is wrong: not XML, not an SSD, a component without source, a connection to a
// system-level connector (not supported), a parameter without a value, ...
SystemDescription readSystemDescription(const std::filesystem::path& ssdFile);

}  // namespace avcosim::master
