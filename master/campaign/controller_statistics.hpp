// What the campaign says of each controller under each disturbance, over all plants:
//  - how many plants it is stable on (run_stability.hpp), unstable on, or failed on (an error);
//  - its attenuation of am2 against the open loop of the same plant and disturbance,
//    10 log10(var open / var closed) over the scored window, for every plant where both runs are
//    stable: median, 5th and 95th percentiles (linear between order statistics), the sorted values
//    (the CDF);
//  - the RMS actuator force over the same plants (median and 95th percentile);
//  - the worst plant: the unstable one with the fastest growth, else the first that failed, else
//    the one with the least attenuation.
#pragma once

#include "master/campaign/case_result.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace avcosim::campaign {

struct Distribution {
    double median = 0.0, p5 = 0.0, p95 = 0.0, min = 0.0, max = 0.0;
};

struct ControllerStatistics {
    std::size_t controller = 0, disturbance = 0;  // into kControllers, kDisturbances
    std::size_t plants = 0, stable = 0, unstable = 0, failed = 0;
    std::vector<double> attenuationDb;  // sorted, one per plant with both runs stable
    std::optional<Distribution> attenuation, forceRms;  // absent when no plant has an attenuation
    std::size_t worstCase = 0;
    std::optional<double> worstAttenuationDb;  // when the worst case has one
};

// The p-quantile (0 <= p <= 1) of sorted values, linear between order statistics (Hyndman and Fan
// type 7, as numpy's default). Throws std::invalid_argument for no values or p outside [0, 1].
double quantile(const std::vector<double>& sorted, double p);

// Attenuation of a closed-loop case against its open loop, when both are stable.
std::optional<double> attenuationDb(const CaseResult& open, const CaseResult& closed);
// The same for case caseIndex; results: one per case, indexed by case (results[i].index == i).
std::optional<double> attenuationDb(const std::vector<CaseResult>& results, std::size_t caseIndex);

// One entry per controller other than the open loop and per disturbance, in kControllers then
// kDisturbances order; results as above. Throws std::invalid_argument when results is not one
// per case of whole plants.
std::vector<ControllerStatistics> controllerStatistics(const std::vector<CaseResult>& results);

}  // namespace avcosim::campaign
