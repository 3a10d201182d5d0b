#include "master/studies/comparison/controller_step_timing.hpp"

#include "core/lti/held_input_stepper.hpp"
#include "master/stepping/loaded_component.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace avcosim::master::comparison {

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

// Runs stepSample(n) -> u for n = 0 .. samples - 2 with the inputs of t_n+1, timing only what
// stepSample times itself, and compares with the recorded u(t_n+1).
template <typename Step>
StepTiming replay(const RunRecord& run, Step&& stepSample) {
    if (run.time.size() < 2) throw std::invalid_argument("controller timing: the record holds no step");
    StepTiming t;
    Clock::duration spent{};
    for (std::size_t n = 0; n + 1 < run.time.size(); ++n) {
        const double u = stepSample(n, spent);
        t.maxDeviation = std::max(t.maxDeviation, std::abs(u - run.u[n + 1]));
        ++t.samples;
    }
    t.secondsPerSample = seconds(spent) / double(t.samples);
    return t;
}

}  // namespace

StepTiming timeControllerFmu(const ComparedController& controller, const RunRecord& run, double h) {
    SystemDescription system;
    system.name = "controller_replay";
    system.components = {controller.unit};
    std::vector<LoadedComponent> loaded = loadComponents(system);
    importer::Instance& instance = *loaded.front().instance;
    const auto& description = loaded.front().description();
    const double stop = run.time.back();
    instance.setupExperiment(run.time.front(), stop);
    instance.enterInitializationMode();
    instance.exitInitializationMode();

    if (controller.measurements.size() != 2)
        throw std::invalid_argument("controller timing: expected the two measurements am1, am2");
    const std::array<unsigned, 2> inputs{description.at(controller.measurements[0].second).valueReference,
                                         description.at(controller.measurements[1].second).valueReference};
    const std::array<unsigned, 1> output{description.at(controller.output).valueReference};
    std::array<double, 2> y{};
    std::array<double, 1> u{};
    const StepTiming t = replay(run, [&](std::size_t n, Clock::duration& spent) {
        y = {run.am1[n + 1], run.am2[n + 1]};
        instance.setReal(inputs, y);
        const auto start = Clock::now();
        instance.doStep(run.time[n], h);
        spent += Clock::now() - start;
        instance.getReal(output, u);
        return u[0];
    });
    instance.terminate();
    return t;
}

StepTiming timeLtiCore(const lti::StateSpace& controller, const RunRecord& run, double h) {
    lti::HeldInputStepper stepper(controller);
    stepper.prepare(h);
    Eigen::Vector2d y;
    Eigen::VectorXd u(1);
    return replay(run, [&](std::size_t n, Clock::duration& spent) {
        y << run.am1[n + 1], run.am2[n + 1];
        const auto start = Clock::now();
        stepper.advance(y);
        stepper.output(y, u);
        spent += Clock::now() - start;
        return u(0);
    });
}

StepTiming timeAdaptiveCore(const ControlCase& rls, const PathEstimates& paths,
                            const RunRecord& run) {
    CoreController filter(rls, paths);
    return replay(run, [&](std::size_t n, Clock::duration& spent) {
        const auto start = Clock::now();
        const double u = filter.step(run.am1[n + 1], run.am2[n + 1]);
        spent += Clock::now() - start;
        return u;
    });
}

double clockReadSeconds() {
    constexpr int kReads = 100000;
    Clock::duration spent{};
    for (int i = 0; i < kReads; ++i) {
        const auto start = Clock::now();
        spent += Clock::now() - start;
    }
    return seconds(spent) / kReads;
}

}  // namespace avcosim::master::comparison
