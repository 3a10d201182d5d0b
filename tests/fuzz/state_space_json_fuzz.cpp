// The LtiController's state-space JSON. Contract: a valid StateSpace, or std::invalid_argument
// (malformed) / std::runtime_error (unreadable).
#include "tests/fuzz/fuzz_target.hpp"

#include "core/lti/state_space_json.hpp"

#include <cstdlib>
#include <stdexcept>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        const auto system = avcosim::lti::readStateSpaceJson(avcosim::fuzz::writeScratchFile("system.json", data, size));
        system.validate();  // what is accepted must be consistent; throws (uncaught: a finding) otherwise
    } catch (const std::invalid_argument&) {
    } catch (const std::runtime_error&) {
    }
    return 0;
}
