// Compares two metrics.json files of the same study figure by figure: every number equal to a
// relative tolerance, every string, boolean and null equal, the same keys on both sides. Timings
// (wall-clock figures, which no two runs share) are counted apart and not compared.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace avcosim::study_metrics {

struct Comparison {
    std::size_t compared = 0;          // leaves compared (numbers, strings, booleans, nulls)
    std::size_t timingsSkipped = 0;    // timing leaves left out
    std::vector<std::string> differences;  // "<path>: <before> vs <after>", one per leaf or key
};

// Whether the leaf at this path (keys from the root, "figures" then the figure's name for a
// figure) is a wall-clock timing: a key ending in "seconds" or "seconds_per_sample", or a figure
// named "..._synthesis_time", "clock_read_time", "..._step_time" or "..._time_per_sample".
bool isTiming(const std::vector<std::string>& path);

// |before - after| <= relativeTolerance * max(|before|, |after|) for numbers.
Comparison compareMetrics(const nlohmann::json& before, const nlohmann::json& after, double relativeTolerance);

}  // namespace avcosim::study_metrics
