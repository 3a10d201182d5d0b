// Reads a Structure from a URDF file: urdfdom parses the standard part (links, masses,
// prismatic joints), tinyxml2 the project's avcosim:structure extension in the same file.
#pragma once

#include "core/plant/structure.hpp"

#include <filesystem>
#include <stdexcept>

namespace avcosim::plant {

// Every message starts with the file's path and says what is wrong and where.
struct StructureError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Throws StructureError for a missing or unreadable file, malformed XML, a URDF urdfdom rejects,
// a cart without <inertial><mass>, a cart not on a prismatic joint from the ground, a missing or
// unknown element or attribute in the extension, unknown cart names or out-of-range values.
Structure loadStructure(const std::filesystem::path& urdf);

}  // namespace avcosim::plant
