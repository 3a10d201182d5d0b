// Where studies and tests find what the build made: the packed units (the environment variable
// AVCOSIM_FMU_DIR when set, else the build tree's FMU folder fixed at build time) and the robust
// study's designs (AVCOSIM_ROBUST_DESIGN_DIR, else the build tree's design folder); and the plant
// structures the plant unit ships, in the source tree.
#pragma once

#include <filesystem>
#include <string>

namespace avcosim::master {

std::filesystem::path fmuDirectory();

// fmuDirectory()/<modelIdentifier>.fmu; throws std::runtime_error saying how to build or
// point to it when the file is missing.
std::filesystem::path packedFmu(const std::string& modelIdentifier);

// The folder of the robust designs' record (robust_problem/design_record.hpp); throws
// std::runtime_error saying how to build or point to it when it holds no record.
std::filesystem::path robustDesignDirectory();

// The structure file the plant unit ships as resources/<name>.urdf ("robust_study",
// "adaptive_study"), from the source tree.
std::filesystem::path plantStructureFile(const std::string& name);

}  // namespace avcosim::master
