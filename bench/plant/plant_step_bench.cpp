// Cost of one ThreeCartPlant doStep: exact ZOH map against CVODE, at the robust study's 0.01 s
// and the adaptive study's 1/1600 s, on the unit class (no FMI call overhead).
#include "fmu_plant/three_cart_plant/three_cart_plant.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>

namespace {

class BenchContext final : public avcosim::fmi::Context {
public:
    const std::string& resourceDirectory() const override { return resources_; }
    const std::string& instanceName() const override { return name_; }
    void log(const char*, const std::string&) const override {}

private:
    std::string resources_ = AVCOSIM_PLANT_RESOURCE_DIR;
    std::string name_ = "bench";
};

void plantStep(benchmark::State& state, const char* structure, const char* integrator, double h) {
    avcosim::plant::ThreeCartPlant plant;
    avcosim::fmi::Registry registry;
    plant.declare(registry);
    std::map<std::string, void*> storage;
    for (const auto& v : registry.variables()) storage[v.spec.name] = v.storage;
    *static_cast<std::string*>(storage["structure"]) = structure;
    *static_cast<std::string*>(storage["integrator"]) = integrator;
    *static_cast<double*>(storage["sensorNoiseStd"]) = 1e-3;
    auto& u = *static_cast<double*>(storage["u"]);
    auto& d = *static_cast<double*>(storage["d"]);
    const BenchContext context;
    plant.initialize(context, 0.0);
    double t = 0.0;
    for (auto _ : state) {
        // A moving input so that CVODE has real work at every restart.
        u = std::sin(60.0 * t);
        d = std::cos(45.0 * t);
        plant.computeOutputs();
        plant.doStep(t, h);
        t += h;
        benchmark::DoNotOptimize(storage);
    }
    state.counters["realtime_factor"] =
        benchmark::Counter(h * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK_CAPTURE(plantStep, robust_exact_h0_01, "robust_study", "exact", 0.01);
BENCHMARK_CAPTURE(plantStep, robust_cvode_h0_01, "robust_study", "cvode", 0.01);
BENCHMARK_CAPTURE(plantStep, adaptive_exact_h1_1600, "adaptive_study", "exact", 1.0 / 1600);
BENCHMARK_CAPTURE(plantStep, adaptive_cvode_h1_1600, "adaptive_study", "cvode", 1.0 / 1600);
BENCHMARK_CAPTURE(plantStep, adaptive_exact_h0_01, "adaptive_study", "exact", 0.01);
BENCHMARK_CAPTURE(plantStep, adaptive_cvode_h0_01, "adaptive_study", "cvode", 0.01);

}  // namespace

BENCHMARK_MAIN();
