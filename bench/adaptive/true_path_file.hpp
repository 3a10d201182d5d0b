// The adaptive-study plant's exact 1600 Hz impulse response of one path, written as a FIR file,
// for the benchmarks' loops (their secondary and coupling estimates).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

namespace avcosim::bench {

// Writes folder/<key>.json with the first `taps` taps of path `key` ("secondary", "coupling", ...)
// and returns its name.
std::string writeTruePathFile(const std::filesystem::path& folder, const std::string& key, std::size_t taps);

}  // namespace avcosim::bench
