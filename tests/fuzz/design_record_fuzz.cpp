// The robust designs' record (designs.json) as the robust study reads it, beside the controller
// files of a small record written at start. Contract: RobustDesigns, or std::invalid_argument
// (malformed) / std::runtime_error (unreadable).
#include "tests/fuzz/fuzz_target.hpp"
#include "tests/fuzz/small_design_record.hpp"

#include "core/robust_problem/design_record.hpp"

#include <stdexcept>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::filesystem::path folder = [] {
        const auto f = avcosim::fuzz::scratchFolder() / "designs";
        avcosim::robust_problem::writeDesignRecord(avcosim::fuzz::smallDesignRecord(), f);
        return f;
    }();
    avcosim::fuzz::writeScratchFile("designs/designs.json", data, size);
    try {
        avcosim::robust_problem::readDesignRecord(folder);
    } catch (const std::invalid_argument&) {
    } catch (const std::runtime_error&) {
    }
    return 0;
}
