// The products of a finished campaign, written into its folder from the results of every case:
//  - campaign.json: the settings, the sampling ranges, per controller and disturbance the
//    statistics (controller_statistics.hpp) with the worst plant's parameters and the command
//    that re-runs it alone, every plant's parameters and every case's result. It holds no
//    timing, so it depends on the settings alone: the same from one process or many, in one run
//    or resumed;
//  - cases.csv: one row per case (status, attenuation, figures, wall-clock seconds, the plant's
//    parameters, the message);
//  - summary.md: the statistics as a table, the failed cases, the run's throughput;
//  - attenuation_cdf.png (gnuplot, with its .gp script) from attenuation_cdf_<controller>_<disturbance>.csv;
//  - attenuation_vs/<parameter>.png: the attenuation of every plant against each sampled parameter.
#pragma once

#include "master/campaign/campaign_settings.hpp"
#include "master/campaign/case_result.hpp"
#include "master/campaign/plant_sample.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <vector>

namespace avcosim::campaign {

// Everything campaign.json is made of.
struct CampaignRecord {
    CampaignSettings settings;
    PlantSample nominal;               // the structure file's plant, around which the ranges lie
    std::vector<PlantSample> plants;   // one per plant
    std::vector<CaseResult> results;   // one per case, in case order
};

struct CampaignThroughput {
    int processes = 1;
    std::size_t casesRun = 0;  // by this run (a resumed run skips the finished ones)
    double seconds = 0.0;      // wall clock of this run's cases
};

// The contents of campaign.json. Throws as controllerStatistics.
nlohmann::ordered_json campaignJson(const CampaignRecord& record);

// Writes every product. Throws std::runtime_error naming a file that cannot be written; a plot
// that cannot be drawn is said so in summary.md instead.
void writeCampaignOutputs(const std::filesystem::path& folder, const CampaignRecord& record,
                          const CampaignThroughput& throughput);

// The command line that runs case index of this campaign alone.
std::string rerunCommand(const CampaignSettings& settings, std::size_t caseIndex);

}  // namespace avcosim::campaign
