// How a study runs a co-simulation: the system runs from memory and the recorded variables are
// kept by an in-memory recorder, which is what the study scores; the CSV (and its .notes.txt)
// the master writes beside it is a product of the study, never read back.
#pragma once

#include "master/recorder/time_series_recorder.hpp"
#include "master/stepping/run_requests.hpp"
#include "master/system/system_description.hpp"

namespace avcosim::master {

struct RecordedRun {
    RunSummary summary;
    TimeSeriesRecorder series;  // time and the request's recorded columns, as the CSV holds them
    double seconds = 0.0;       // wall clock of the whole run: loading the units, stepping, CSV
};

// Runs the system as runSystem does. Throws what runSystem throws; the CSV then holds the rows
// recorded up to the failure.
RecordedRun runRecorded(const SystemDescription& system, const RunRequest& request);

}  // namespace avcosim::master
