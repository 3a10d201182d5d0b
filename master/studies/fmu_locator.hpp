// Where studies and tests find the packed units: the environment variable AVCOSIM_FMU_DIR
// when set, else the build tree's FMU folder fixed at build time.
#pragma once

#include <filesystem>
#include <string>

namespace avcosim::master {

std::filesystem::path fmuDirectory();

// fmuDirectory()/<modelIdentifier>.fmu; throws std::runtime_error saying how to build or
// point to it when the file is missing.
std::filesystem::path packedFmu(const std::string& modelIdentifier);

}  // namespace avcosim::master
