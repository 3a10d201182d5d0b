// What a run hands its recorded values to, as libcosim's observers: a CSV file writer is one
// (recorder/csv_file_observer.hpp), an in-memory time series another
// (recorder/time_series_recorder.hpp). Nothing needs to read back a file the run just wrote.
//
// CoSimulation::run calls, in this order: runStarting once, before the units are initialised;
// pointObserved at every communication point, the start included; runEnded once, after the last
// point or, when the run fails, before the error propagates.
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace avcosim::master {

class Observer {
public:
    virtual ~Observer() = default;

    // columns: the recorded variables, in the order of every pointObserved's values; points: how
    // many communication points the run will have (start included), so that storage is sized
    // once. May throw (a file that cannot be created): the run then fails before it starts.
    virtual void runStarting(std::span<const std::string> columns, std::int64_t points) = 0;
    // Called from the step loop: must not allocate beyond what runStarting sized, nor log.
    // values.size() equals the number of columns. May throw (a write error): the run fails.
    virtual void pointObserved(double time, std::span<const double> values) = 0;
    // Makes everything observed so far durable; called on success and on failure.
    virtual void runEnded() = 0;
};

}  // namespace avcosim::master
