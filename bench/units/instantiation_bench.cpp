// Cost of bringing each packed unit up and down through its FMI 2.0 C ABI, as an importer pays
// it per instance: fmi2Instantiate, fmi2SetupExperiment, initialisation on the model
// description's start values, one fmi2DoStep of the DefaultExperiment's step size (where a unit
// does work it puts off until the step size is known: the LTI controllers' exact discretisation)
// and fmi2FreeInstance. The FMU is unpacked and its library opened once per unit, outside the
// timing; the Time column is the wall time of one cycle. Instances of one LTI controller share
// its parsed model and step map (fmu_controllers/lti_controller/shared_controller_models), so the
// figures are those of every instance after the first. Needs the packed units (AVCOSIM_FMU_DIR or
// the build tree's fmus/).
#include "master/importer/fmu.hpp"
#include "master/importer/instance.hpp"
#include "master/studies/common/fmu_locator.hpp"

#include <benchmark/benchmark.h>

#include <memory>
#include <string>

namespace {

using namespace avcosim;

constexpr const char* kUnits[] = {"ThreeCartPlant",      "DisturbanceSource",
                                  "LtiController",       "HinfController",
                                  "MuController",        "MixedMuController",
                                  "MixedMuReducedController", "MuForceTermsController",
                                  "MixedMuForceTermsController", "MixedMuForceTermsReducedController",
                                  "NlmsIdentifier",      "FxlmsController",
                                  "FeedbackFxlmsController", "RlsFeedforwardController"};

// stepped: whether the cycle includes the first doStep.
void instanceCycle(benchmark::State& state, const std::string& unit, bool stepped) {
    const std::shared_ptr<importer::Fmu> fmu = importer::Fmu::load(master::packedFmu(unit));
    const auto& description = fmu->description();
    const double start = description.startTime.value_or(0.0);
    const double step = description.stepSize.value_or(1e-3);
    for (auto _ : state) {
        importer::Instance instance(fmu, "bench");
        instance.setupExperiment(start);
        instance.enterInitializationMode();
        instance.exitInitializationMode();
        if (stepped) instance.doStep(start, step);
    }
}

const bool registered = [] {
    for (const char* unit : kUnits) {
        benchmark::RegisterBenchmark((std::string("Initialised/") + unit).c_str(),
                                     [unit](benchmark::State& s) { instanceCycle(s, unit, false); })
            ->Unit(benchmark::kMicrosecond);
        benchmark::RegisterBenchmark((std::string("InitialisedAndStepped/") + unit).c_str(),
                                     [unit](benchmark::State& s) { instanceCycle(s, unit, true); })
            ->Unit(benchmark::kMicrosecond);
    }
    return true;
}();

}  // namespace

BENCHMARK_MAIN();
