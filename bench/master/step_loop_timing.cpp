#include "bench/master/step_loop_timing.hpp"

#include "master/recorder/csv_file_observer.hpp"
#include "master/stepping/co_simulation.hpp"

#include <algorithm>
#include <array>
#include <ctime>
#include <cstring>
#include <stdexcept>
#include <sys/resource.h>
#include <utility>

namespace avcosim::bench {

namespace {

// Stamps the clock at the first and at the last communication point, after the observers before
// it, so that the span covers every step of the loop and nothing of loading or initialising.
class StepLoopClock final : public master::Observer {
public:
    void runStarting(std::span<const std::string>, std::int64_t points) override { last_ = points - 1; }
    void pointObserved(double, std::span<const double>) override {
        if (seen_ == 0) first_ = threadCpuSeconds();
        if (seen_ == last_) end_ = threadCpuSeconds();
        ++seen_;
    }
    void runEnded() override {}
    double secondsPerStep() const { return last_ > 0 ? (end_ - first_) / static_cast<double>(last_) : 0.0; }

private:
    std::int64_t seen_ = 0, last_ = 0;
    double first_ = 0.0, end_ = 0.0;
};

std::pair<std::string, std::string> split(const std::string& column) {
    const auto dot = column.find('.');
    if (dot == std::string::npos) throw std::runtime_error("column '" + column + "' is not <component>.<variable>");
    return {column.substr(0, dot), column.substr(dot + 1)};
}

const importer::ModelVariable& realVariable(const master::LoadedComponent& c, const std::string& name,
                                            const std::string& context) {
    const importer::ModelVariable& v = c.variable(name, context);
    if (v.type != importer::VarType::Real)
        throw std::runtime_error(context + ": the direct loop moves Real variables only, " + c.name + "." + name +
                                 " is not one");
    return v;
}

void check(fmi2Status status, const master::LoadedComponent& c, const char* function) {
    if (status != fmi2OK)
        throw std::runtime_error("direct loop: " + c.name + ": " + function + " returned status " +
                                 std::to_string(static_cast<int>(status)));
}

}  // namespace

MasterLoopTime timeMasterLoop(const master::SystemDescription& system, const master::TimeGrid& grid,
                              master::Algorithm algorithm, const std::vector<std::string>& recorded,
                              const std::optional<std::filesystem::path>& csv) {
    master::CoSimulation simulation(system, {algorithm, recorded});
    MasterLoopTime result;
    result.steppingOrder = simulation.steppingOrder();
    StepLoopClock clock;
    std::optional<master::CsvFileObserver> file;
    std::vector<master::Observer*> observers;
    if (csv) observers.push_back(&file.emplace(*csv));
    observers.push_back(&result.series);
    observers.push_back(&clock);
    simulation.run(grid, observers);
    result.secondsPerStep = clock.secondsPerStep();
    return result;
}

DirectUnitLoop::DirectUnitLoop(const master::SystemDescription& system, const std::vector<std::string>& order,
                               const std::vector<std::string>& recorded) {
    for (auto& loaded : master::loadComponents(system)) units_.push_back({std::move(loaded), {}, {}, {}, {}, {}});
    for (const auto& name : order) order_.push_back(unitIndex(name));
    if (order_.size() != units_.size()) throw std::runtime_error("direct loop: the order must name every unit once");

    // Outputs first, so that their storage is sized before inputs and records point into it.
    const auto outputIndex = [](Unit& u, unsigned ref) {
        const auto at = std::find(u.outputRefs.begin(), u.outputRefs.end(), ref);
        if (at != u.outputRefs.end()) return static_cast<std::size_t>(at - u.outputRefs.begin());
        u.outputRefs.push_back(ref);
        return u.outputRefs.size() - 1;
    };
    std::vector<std::pair<std::size_t, std::size_t>> inputSources, recordedSources;  // (unit, output index)
    for (const auto& k : system.connections) {
        Unit& from = units_[unitIndex(k.startElement)];
        const std::string context = "connection " + k.text();
        inputSources.emplace_back(unitIndex(k.startElement),
                                  outputIndex(from, realVariable(from.loaded, k.startConnector, context).valueReference));
    }
    for (const auto& column : recorded) {
        const auto [component, variable] = split(column);
        Unit& u = units_[unitIndex(component)];
        recordedSources.emplace_back(unitIndex(component),
                                     outputIndex(u, realVariable(u.loaded, variable, column).valueReference));
    }
    for (Unit& u : units_) u.outputs.assign(u.outputRefs.size(), 0.0);
    for (std::size_t i = 0; i < system.connections.size(); ++i) {
        const auto& k = system.connections[i];
        Unit& to = units_[unitIndex(k.endElement)];
        const auto [source, output] = inputSources[i];
        to.inputRefs.push_back(realVariable(to.loaded, k.endConnector, "connection " + k.text()).valueReference);
        to.sources.push_back(&units_[source].outputs[output]);
    }
    for (Unit& u : units_) u.inputs.assign(u.inputRefs.size(), 0.0);
    for (const auto& [unit, output] : recordedSources) recorded_.push_back(&units_[unit].outputs[output]);
}

std::size_t DirectUnitLoop::unitIndex(const std::string& name) const {
    for (std::size_t i = 0; i < units_.size(); ++i)
        if (units_[i].loaded.name == name) return i;
    throw std::runtime_error("direct loop: no component named '" + name + "'");
}

void DirectUnitLoop::record(std::size_t point) {
    for (std::size_t j = 0; j < recorded_.size(); ++j) columns_[j][point] = *recorded_[j];
}

double DirectUnitLoop::run(const master::TimeGrid& grid) {
    if (std::exchange(ran_, true)) throw std::logic_error("direct loop: run() once per loop, the units are terminated");
    const auto points = static_cast<std::size_t>(grid.steps() + 1);
    columns_.assign(recorded_.size(), std::vector<double>(points, 0.0));
    const auto getOutputs = [](Unit& u) {
        check(u.loaded.fmu->functions().getReal(u.loaded.instance->component(), u.outputRefs.data(),
                                                u.outputRefs.size(), u.outputs.data()),
              u.loaded, "fmi2GetReal");
    };
    for (Unit& u : units_) {
        u.loaded.instance->setupExperiment(grid.startTime(), grid.stopTime());
        u.loaded.instance->enterInitializationMode();
        u.loaded.instance->exitInitializationMode();
        getOutputs(u);
    }
    record(0);
    const double begin = threadCpuSeconds();
    for (std::int64_t n = 0; n < grid.steps(); ++n) {
        const double t = grid.time(n), h = grid.stepLength(n);
        for (std::size_t i : order_) {
            Unit& u = units_[i];
            const fmi2Component component = u.loaded.instance->component();
            const importer::Fmi2Functions& f = u.loaded.fmu->functions();
            for (std::size_t k = 0; k < u.inputs.size(); ++k) u.inputs[k] = *u.sources[k];
            check(f.setReal(component, u.inputRefs.data(), u.inputRefs.size(), u.inputs.data()), u.loaded,
                  "fmi2SetReal");
            check(f.doStep(component, t, h, fmi2True), u.loaded, "fmi2DoStep");
            getOutputs(u);
        }
        record(static_cast<std::size_t>(n + 1));
    }
    const double seconds = threadCpuSeconds() - begin;
    for (Unit& u : units_) u.loaded.instance->terminate();
    return seconds / static_cast<double>(grid.steps());
}

bool sameValues(const master::TimeSeriesRecorder& series, const std::vector<std::vector<double>>& columns) {
    if (series.names().size() != columns.size()) return false;
    for (std::size_t j = 0; j < columns.size(); ++j) {
        const std::vector<double>& recorded = series.column(series.names()[j]);
        if (recorded.size() != columns[j].size() ||
            std::memcmp(recorded.data(), columns[j].data(), recorded.size() * sizeof(double)) != 0)
            return false;
    }
    return true;
}

double threadCpuSeconds() {
    timespec now{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
    return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

double peakResidentMiB() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

}  // namespace avcosim::bench
