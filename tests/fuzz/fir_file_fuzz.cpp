// FIR coefficient files, JSON or text by the file name: the first input byte chooses which (odd:
// JSON), the rest is the file. Contract: a FirModel, or FirFileError.
#include "tests/fuzz/fuzz_target.hpp"

#include "core/adaptive/fir_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    try {
        avcosim::adaptive::readFirFile(
            avcosim::fuzz::writeScratchFile(data[0] % 2 == 1 ? "path.json" : "path.txt", data + 1, size - 1));
    } catch (const avcosim::adaptive::FirFileError&) {
    }
    return 0;
}
