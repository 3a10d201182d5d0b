// The unit kinds whose FMU state is fuzzed (every kind of unit the project exports; the robust
// controllers are LtiControllers with their own resource), each with what it needs to be stepped.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace avcosim::fuzz {

struct UnitKind {
    std::string id;                                         // modelIdentifier, <id>.fmu in the build
    std::vector<std::pair<std::string, std::string>> starts;  // set before initialization
    double step = 0.0;                                       // communication step the unit accepts
};

const std::vector<UnitKind>& unitKinds();
// Throws std::invalid_argument for an id that is not among unitKinds().
const UnitKind& unitKind(const std::string& id);
// The packed FMU of this build.
std::filesystem::path fmuFile(const UnitKind& kind);

}  // namespace avcosim::fuzz
