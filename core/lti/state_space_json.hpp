// The project's controller file format: one state-space system as JSON.
//
//   {"A": [[...], ...], "B": [[...]], "C": [[...]], "D": [[...]],
//    "inputs": ["y1", ...], "outputs": ["u", ...], "sample_time": 0}
//
// Matrices are arrays of rows. A matrix with no entries (any dimension zero, e.g. A, B and C of
// a static gain) is written [] and its shape follows from the others: n from A, the number of
// inputs from B, D or "inputs", the number of outputs from C, D or "outputs". "inputs",
// "outputs" (default: unnamed) and "sample_time" (default 0 = continuous; > 0 = discrete period
// in seconds) are optional; A, B, C and D are required. Every entry must be a finite number.
#pragma once

#include "core/lti/state_space.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace avcosim::lti {

// Throws std::invalid_argument naming the source, the matrix and the sizes for malformed data,
// std::runtime_error when the file cannot be read.
StateSpace readStateSpaceJson(const std::filesystem::path& file);
// The text of such a file; source names it in messages.
StateSpace parseStateSpaceJson(std::string_view text, const std::string& source);
StateSpace stateSpaceFromJson(const nlohmann::json& document, const std::string& source);
// The whole content of a file; throws std::runtime_error when it cannot be read.
std::string readStateSpaceText(const std::filesystem::path& file);

// Writes every entry with the shortest decimal form that reads back to the same double, so a
// write/read round trip is exact. Throws for an invalid or non-finite system.
void writeStateSpaceJson(const StateSpace& system, const std::filesystem::path& file);
nlohmann::json stateSpaceToJson(const StateSpace& system);

}  // namespace avcosim::lti
