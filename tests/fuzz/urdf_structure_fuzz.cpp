// The plant's structure file: URDF (urdfdom) with the avcosim:structure extension (tinyxml2).
// Contract: a Structure, or StructureError.
#include "tests/fuzz/fuzz_target.hpp"

#include "core/plant/structure_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        avcosim::plant::loadStructure(avcosim::fuzz::writeScratchFile("structure.urdf", data, size));
    } catch (const avcosim::plant::StructureError&) {
    }
    return 0;
}
