// The master's step loop set against the same units called directly, for the benchmarks that
// print the master's cost per communication step (closed loop, adaptive study). Only the loop is
// timed: loading, unpacking and initialising the units are paid once per run and left out. Times
// are the CPU time of the stepping thread, so that other work on a shared machine does not count.
#pragma once

#include "master/recorder/time_series_recorder.hpp"
#include "master/stepping/algorithm.hpp"
#include "master/stepping/loaded_component.hpp"
#include "master/stepping/time_grid.hpp"
#include "master/system/system_description.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace avcosim::bench {

struct MasterLoopTime {
    double secondsPerStep = 0.0;
    std::vector<std::string> steppingOrder;
    master::TimeSeriesRecorder series;  // what the run recorded, for comparison with the direct loop
};

// Runs the system through master::CoSimulation with the recorded columns ("<component>.<variable>")
// kept in memory and, when csv is given, written to that file as every run does. Times the loop
// from the first communication point to the last. Throws what CoSimulation throws.
MasterLoopTime timeMasterLoop(const master::SystemDescription& system, const master::TimeGrid& grid,
                              master::Algorithm algorithm, const std::vector<std::string>& recorded,
                              const std::optional<std::filesystem::path>& csv);

// The same units stepped by a hand-written Gauss-Seidel loop on their fmi2 functions, no master in
// between: per unit and step one fmi2SetReal of its connected inputs, fmi2DoStep and one
// fmi2GetReal of the outputs that are connected or recorded, then the recorded values copied to
// storage sized before the loop. Real connections only; the floor of what calling the units costs.
class DirectUnitLoop {
public:
    // order: component names, every component once (the master's Gauss-Seidel order, so that the
    // two loops compute the same values). Throws std::runtime_error for an unknown name, a
    // non-Real connection or recorded variable, or a unit that fails to load.
    DirectUnitLoop(const master::SystemDescription& system, const std::vector<std::string>& order,
                   const std::vector<std::string>& recorded);

    // Initialises the units at the grid's start, steps to its stop time, terminates them and
    // returns the seconds per step of the loop. Once per DirectUnitLoop (the units end
    // terminated): std::logic_error the second time. Throws std::runtime_error naming the unit
    // and the function when a call does not return fmi2OK.
    double run(const master::TimeGrid& grid);
    // The recorded values of the last run, by column, the start point included.
    const std::vector<std::vector<double>>& columns() const { return columns_; }

private:
    struct Unit {
        master::LoadedComponent loaded;
        std::vector<unsigned> inputRefs;
        std::vector<double> inputs;
        std::vector<const double*> sources;  // into other units' outputs, by input
        std::vector<unsigned> outputRefs;
        std::vector<double> outputs;  // sized at construction: sources point into it
    };
    std::size_t unitIndex(const std::string& name) const;
    void record(std::size_t point);

    std::vector<Unit> units_;
    std::vector<std::size_t> order_;
    std::vector<const double*> recorded_;
    std::vector<std::vector<double>> columns_;
    bool ran_ = false;
};

// True when every recorded column of the master's run holds the same doubles, bit for bit, as the
// direct loop's.
bool sameValues(const master::TimeSeriesRecorder& series, const std::vector<std::vector<double>>& columns);

// CPU time of the calling thread, in seconds (CLOCK_THREAD_CPUTIME_ID).
double threadCpuSeconds();

// Peak resident memory of this process so far, in MiB (getrusage).
double peakResidentMiB();

}  // namespace avcosim::bench
