// An FMU archive as the importer opens it: unpacked into a fresh folder, then its
// modelDescription.xml parsed when there is one. Its library is not loaded: loading one runs its
// code. Contract: unpacked below the folder (nothing written elsewhere), or ImportError.
#include "tests/fuzz/fuzz_target.hpp"

#include "master/importer/archive.hpp"
#include "master/importer/import_error.hpp"
#include "master/importer/model_description.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto archive = avcosim::fuzz::writeScratchFile("unit.fmu", data, size);
    const auto folder = avcosim::fuzz::scratchFolder() / "unpacked";
    std::filesystem::remove_all(folder);
    std::filesystem::create_directory(folder);
    try {
        avcosim::importer::extractArchive(archive, folder);
        if (std::filesystem::is_regular_file(folder / "modelDescription.xml"))
            avcosim::importer::parseModelDescription(folder / "modelDescription.xml");
    } catch (const avcosim::importer::ImportError&) {
    }
    return 0;
}
