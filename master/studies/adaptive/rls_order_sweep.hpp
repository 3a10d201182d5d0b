// The order of the adaptive study's RLS row, chosen by a sweep on the continuous plant: at each
// order the attenuation, the best fixed filter of that length, the convergence time and the
// controller's cost per sample in both least-squares forms; the smallest order within 1 dB of
// the sweep's best attenuation is chosen, so that the row pays for no taps that do not help.
#pragma once

#include "master/studies/common/control_cases.hpp"
#include "master/studies/common/study_report.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace avcosim::master::adaptive_study {

// The study's RLS case at `order` taps under another metrics key (its title says the order).
ControlCase rlsAtOrder(const ControlCase& rls, std::size_t order, const std::string& key);

// One scored run of the sweep, as the study scores its rows.
struct SweepRun {
    double attenuationDb = 0.0, bestFixedDb = 0.0, timeTo3dB = -1.0;
    nlohmann::ordered_json metrics;  // the run's figures with the CSV and windows they come from
};

struct RlsOrderSweepRow {
    std::size_t order = 0;
    SweepRun run;
    double fastSecondsPerSample = 0.0, squareRootSecondsPerSample = 0.0;  // the controller alone
};

struct RlsOrderSweep {
    std::vector<RlsOrderSweepRow> rows;
    std::size_t chosenOrder = 0;
};

// Runs the case at each order through `run` (a continuous-plant co-simulation, scored), times
// the controller of each order in both forms on `estimates` (the path estimates the runs use),
// and chooses the order. Exceptions of `run` propagate.
RlsOrderSweep sweepRlsOrders(const ControlCase& rls, const std::vector<std::size_t>& orders,
                             const PathEstimates& estimates, const std::function<SweepRun(const ControlCase&)>& run);

// Writes rls_order_sweep.csv into folder, adds the table, the rule and two plots (attenuation
// and best fixed filter, cost per sample, against the order) to the report, and returns the
// sweep's metrics entry (naming that CSV and each run's own metrics).
nlohmann::ordered_json reportRlsOrderSweep(const std::filesystem::path& folder, StudyReport& report,
                                           const RlsOrderSweep& sweep);

}  // namespace avcosim::master::adaptive_study
