#include "master/studies/adaptive/control_loops.hpp"

#include "core/adaptive/path_contribution.hpp"
#include "core/adaptive/study_sample_rate.hpp"
#include "core/signal/gaussian_noise.hpp"
#include "master/studies/common/fir_response.hpp"
#include "master/studies/common/fmu_locator.hpp"
#include "master/studies/common/recorded_run.hpp"
#include "master/studies/common/study_systems.hpp"
#include "master/system/ssd_writer.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

namespace avcosim::master::adaptive_study {

namespace {

constexpr double kPeriod = 1.0 / adaptive::studySampleRate;

std::size_t sampleCount(const LoopTiming& timing) { return std::size_t(std::llround(timing.stopTime / kPeriod)) + 1; }

double seconds(std::chrono::steady_clock::duration d) { return std::chrono::duration<double>(d).count(); }

}  // namespace

SystemDescription continuousLoopSystem(const std::filesystem::path& folder, const std::string& tag,
                                       const ControlCase& c, const LoopTiming& timing,
                                       const std::string& secondaryFile, const std::string& couplingFile,
                                       int noiseSeed) {
    using C = ConnectorKind;
    const auto real = SsdType::Real;
    const ControllerUnit unit = controllerUnit(c, secondaryFile, couplingFile, timing.enableTime);
    SystemDescription system;
    system.name = tag;
    system.folder = folder;
    // The plant comes first in element order: Gauss-Seidel breaks the plant <-> controller cycle there.
    system.components.push_back(adaptivePlant(noiseSeed));
    system.components.push_back(disturbanceUnit(MultisineDisturbance{c.disturbance}));
    std::vector<SsdConnector> connectors{{"e", C::Input, real}, {"u", C::Output, real}};
    if (unit.takesReference) connectors.push_back({"x", C::Input, real});
    system.components.push_back({"controller", packedFmu(unit.modelIdentifier).string(), connectors, unit.parameters});
    system.connections = {{"disturbance", "d", "plant", "d"},
                          {"plant", "am2", "controller", "e"},
                          {"controller", "u", "plant", "u"}};
    if (unit.takesReference) system.connections.push_back({"plant", "am1", "controller", "x"});
    system.defaultExperiment = {0.0, timing.stopTime};
    return system;
}

RunRequest continuousLoopRequest(const std::filesystem::path& folder, const std::string& tag,
                                 const LoopTiming& timing) {
    return {{std::nullopt, timing.stopTime, kPeriod}, Algorithm::GaussSeidel,
            {"plant.am2", "controller.u", "disturbance.d"}, folder / (tag + "_record.csv")};
}

LoopRecord runContinuousLoop(const std::filesystem::path& folder, const std::string& tag, const ControlCase& c,
                             const LoopTiming& timing, const std::string& secondaryFile,
                             const std::string& couplingFile, int noiseSeed) {
    const SystemDescription system =
        continuousLoopSystem(folder, tag, c, timing, secondaryFile, couplingFile, noiseSeed);
    writeSystemDescription(system, folder / (tag + ".ssd"));
    const RecordedRun run = runRecorded(system, continuousLoopRequest(folder, tag, timing));
    const auto& order = run.summary.steppingOrder;
    if (order.empty() || order.front() != "disturbance" || order.at(1) != "plant")
        throw std::runtime_error(tag + ": expected the stepping order disturbance, plant, controller");
    return {run.series.time(), run.series.column("plant.am2"), run.series.column("controller.u"),
            run.series.column("disturbance.d"), run.seconds / double(run.series.rows())};
}

LoopRecord runFirLoop(const ControlCase& c, const FirPlant& plant, const PathEstimates& estimates,
                      const LoopTiming& timing, int noiseSeed) {
    const std::size_t n = sampleCount(timing);
    CoreController controller(c, estimates);
    adaptive::PathContribution primary(plant.primary, "primary"), image(plant.image, "image"),
        secondary(plant.secondary, "secondary"), coupling(plant.coupling, "coupling");
    signal::GaussianNoise errorNoise(kSensorNoiseStd, std::uint64_t(noiseSeed)),
        referenceNoise(kSensorNoiseStd, std::uint64_t(noiseSeed) + 1);
    LoopRecord r;
    r.time.resize(n);
    r.am2.resize(n);
    r.u.resize(n);
    r.d.resize(n);
    std::chrono::steady_clock::duration controllerTime{};
    std::size_t controlledSamples = 0;
    for (std::size_t k = 0; k < n; ++k) {
        const double t = double(k) * kPeriod;
        // Outputs at t_k from the inputs held over the samples before it, as the plant unit reports them.
        const double e = primary.predicted() + secondary.predicted() + errorNoise.next();
        // Annex C1 leaves the coupling out of FxLMS's reference; C3 models it for RLS. Here it is in
        // whenever the controller compensates it.
        const double x = image.predicted() + (c.compensateCoupling ? coupling.predicted() : 0.0) +
                         referenceNoise.next();
        double u = 0.0;
        if (t < timing.enableTime - 0.5 * kPeriod) {
            controller.observe(x, e);
        } else {
            const auto start = std::chrono::steady_clock::now();
            u = controller.step(x, e);
            controllerTime += std::chrono::steady_clock::now() - start;
            ++controlledSamples;
            if (controller.status() != adaptive::FilterStatus::running)
                throw std::runtime_error(c.key + " on FIR models: " + controller.message());
        }
        const double d = c.disturbance.value(t);
        r.time[k] = t;
        r.am2[k] = e;
        r.u[k] = u;
        r.d[k] = d;
        primary.record(d);
        image.record(d);
        secondary.record(u);
        coupling.record(u);
    }
    r.secondsPerSample = controlledSamples ? seconds(controllerTime) / double(controlledSamples) : 0.0;
    return r;
}

void writeLoopCsv(const std::filesystem::path& file, const LoopRecord& record) {
    writeColumns(file, "time", record.time, {{"am2", record.am2}, {"u", record.u}, {"d", record.d}});
}

}  // namespace avcosim::master::adaptive_study
