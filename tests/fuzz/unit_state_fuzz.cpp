// fmi2DeSerializeFMUstate of one unit kind (AVCOSIM_FUZZ_UNIT), then, when the state is accepted,
// fmi2SetFMUstate, one fmi2DoStep from the state's own time and fmi2GetReal of every Real:
// bytes from outside that reach the unit's saved-state decoding and its step. Contract: every
// call returns (fmi2Error for a state it refuses); no crash, no hang, no leak.
#include "tests/fuzz/fuzz_target.hpp"
#include "tests/fuzz/unit_kinds.hpp"

#include "master/importer/instance.hpp"

#include <cstdio>
#include <cstdlib>

namespace {

using namespace avcosim;

struct LoadedUnit {
    const fuzz::UnitKind& kind = fuzz::unitKind(AVCOSIM_FUZZ_UNIT);
    std::shared_ptr<importer::Fmu> fmu = importer::Fmu::load(fuzz::fmuFile(kind));
    std::vector<unsigned> reals;
    LoadedUnit() {
        for (const auto& v : fmu->description().variables)
            if (v.type == importer::VarType::Real) reals.push_back(v.valueReference);
    }
};

// An instance initialised as the seeds were made; a failure here is the harness's, not a finding.
importer::Instance initialised(const LoadedUnit& unit) {
    try {
        importer::Instance instance(unit.fmu, "fuzzed");
        instance.setupExperiment(0.0);
        for (const auto& [name, value] : unit.kind.starts) instance.setStart(name, value);
        instance.enterInitializationMode();
        instance.exitInitializationMode();
        return instance;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "cannot initialise %s: %s\n", unit.kind.id.c_str(), e.what());
        std::abort();
    }
}

// Loaded before fuzzing starts, so that libFuzzer counts the unit library's coverage from the first input.
const LoadedUnit& loadedUnit() {
    static const LoadedUnit unit;
    return unit;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    loadedUnit();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const LoadedUnit& unit = loadedUnit();
    importer::Instance instance = initialised(unit);
    const auto& f = unit.fmu->functions();
    fmi2Component c = instance.component();
    fmi2FMUstate state = nullptr;
    if (f.deSerializeFMUstate(c, reinterpret_cast<const fmi2Byte*>(data), size, &state) > fmi2Warning) return 0;
    if (f.setFMUstate(c, state) <= fmi2Warning) {
        fmi2Real time = 0.0;
        if (f.getRealStatus(c, fmi2LastSuccessfulTime, &time) <= fmi2Warning &&
            f.doStep(c, time, unit.kind.step, fmi2True) <= fmi2Warning) {
            std::vector<double> values(unit.reals.size());
            f.getReal(c, unit.reals.data(), unit.reals.size(), values.data());
        }
    }
    f.freeFMUstate(c, &state);
    return 0;
}
