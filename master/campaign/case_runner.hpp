// Runs campaign cases through the packed units with the comparison study's own pieces: its
// controllers (contenders.hpp: the H-infinity design in LtiController.fmu, the RLS feedforward
// unit with the nominal plant's exact path models), its disturbances and its co-simulation
// (comparison_run.hpp) on the case's sampled plant. Per plant (case_seed.hpp streams):
//  - the plant's parameters (plant_sample.hpp) and its accelerometer noise sequence;
//  - the disturbance draws: the comparison's 12-tone multisine with tones, amplitudes and phases
//    drawn for this plant, and its coloured noise with its own sequence and the multisine's force
//    RMS, so that the attenuation distributions cover the disturbance draws as well as the plants.
// The open loop and each controller of one plant and disturbance see the same plant, disturbance
// and sensor noise, so that they differ by the control alone.
#pragma once

#include "master/campaign/campaign_cases.hpp"
#include "master/campaign/campaign_settings.hpp"
#include "master/campaign/case_result.hpp"
#include "master/campaign/plant_sample.hpp"
#include "master/studies/comparison/contenders.hpp"
#include "master/studies/comparison/disturbance_cases.hpp"

#include <filesystem>

namespace avcosim::campaign {

class CaseRunner {
public:
    // Designs the comparison's controllers into folder (created when missing). Throws what the
    // design, the structure loader or the file writers throw.
    CaseRunner(const CampaignSettings& settings, std::filesystem::path folder);

    // Runs the case in the folder as case<index>.ssd/.csv; keepRecord false removes those files
    // once scored (their figures are in the result). Never throws for the case itself: an error of
    // the run or of its set-up is the result's message, with status failed.
    CaseResult run(std::size_t index, bool keepRecord) const;

    PlantSample plant(std::size_t plantIndex) const;
    const PlantSample& nominal() const { return nominal_; }
    master::comparison::DisturbanceCase disturbance(const CaseKey& key) const;

private:
    CampaignSettings settings_;
    std::filesystem::path folder_;
    PlantSample nominal_;
    master::comparison::Contenders contenders_;
};

}  // namespace avcosim::campaign
