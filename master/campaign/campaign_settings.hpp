// What defines a campaign: how many plants, the seed of every random stream, how long each case
// runs, and how the springs are sampled. Two runs with the same settings compute the same cases;
// the settings are written beside the results so that --resume continues only the same campaign.
#pragma once

#include "master/campaign/plant_sample.hpp"
#include "master/studies/common/series_window.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>

namespace avcosim::campaign {

// The default campaign (scripts/run-all.sh): 240 cases of the comparison study's length (30 s, scored
// from 10 s), 0.2-0.35 s of CPU each here: under two minutes in one process on this 2-core machine.
inline constexpr std::size_t kDefaultSamples = 40;
inline constexpr double kDefaultStopTime = 30.0;

struct CampaignSettings {
    std::size_t samples = kDefaultSamples;  // plants
    std::uint64_t seed = 1;
    double stopTime = kDefaultStopTime;  // s, of every co-simulation
    SpringSampling springs = SpringSampling::independent;

    // Throws std::invalid_argument naming the setting: no plants, or a stop time under 1 s (a
    // window of less than 2/3 s) or not finite.
    void validate() const;
    bool operator==(const CampaignSettings&) const = default;
};

// Every figure of a case is taken over [T/3, T] (T the stop time): the first third holds the
// plant's and the adaptive filter's transients, as 10 s of the comparison study's 30 s do.
master::Window scoredWindow(const CampaignSettings& settings);

nlohmann::ordered_json toJson(const CampaignSettings& settings);
// Throws std::invalid_argument naming a missing or mistyped key.
CampaignSettings campaignSettingsFromJson(const nlohmann::json& json);

}  // namespace avcosim::campaign
