// An FMI 2.0 modelDescription.xml as the importer reads it. Contract: a ModelDescription, or
// ImportError.
#include "tests/fuzz/fuzz_target.hpp"

#include "master/importer/import_error.hpp"
#include "master/importer/model_description.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        avcosim::importer::parseModelDescription(avcosim::fuzz::writeScratchFile("modelDescription.xml", data, size));
    } catch (const avcosim::importer::ImportError&) {
    }
    return 0;
}
