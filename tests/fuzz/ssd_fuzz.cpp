// An SSP System Structure Description. Contract: a SystemDescription, or SsdError.
#include "tests/fuzz/fuzz_target.hpp"

#include "master/system/ssd_error.hpp"
#include "master/system/ssd_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        avcosim::master::readSystemDescription(avcosim::fuzz::writeScratchFile("system.ssd", data, size));
    } catch (const avcosim::master::SsdError&) {
    }
    return 0;
}
