// NAME=VALUE command-line arguments of the conformance executables.
#pragma once

#include <optional>
#include <string>

#include "tests/conformance/drive.hpp"

namespace avcosim::conformance {

// Appends argv[first..argc) to `starts`; returns the offending argument if one is not NAME=VALUE.
std::optional<std::string> parseStarts(int argc, char** argv, int first, Starts& starts);

}  // namespace avcosim::conformance
