// `avcosim campaign`: the Monte-Carlo robustness campaign of the comparison's controllers. The
// cases (campaign_cases.hpp) are split over the processes of the MPI job (one without mpirun):
// the cases still to run, in index order, dealt out in turn (case k of that list to rank
// k mod size). Each process runs its cases (case_runner.hpp) on its threads, each thread taking
// the next case, and appends each to its results file as it ends (results_log.hpp); rank 0 then
// gathers every process's results over MPI, adds those an earlier run finished, and writes the
// products (campaign_outputs.hpp). A case's numbers
// depend on the settings and its index only, so the products do not depend on the number of
// processes or threads, nor on how often the campaign was stopped and resumed.
#pragma once

#include "master/campaign/campaign_settings.hpp"
#include "master/campaign/mpi_session.hpp"

#include <cstddef>
#include <filesystem>

namespace avcosim::campaign {

// Runs the campaign into folder (created when missing): campaign-settings.json, cases-<rank>.jsonl,
// work/rank<r>/ (the controllers' files and the case being run), then the products. Without
// resume the folder must hold no results files; with resume it must hold the settings file of
// the same settings, and the cases already recorded are not run again. Each process runs its
// cases on `threads` threads. Throws std::invalid_argument for bad settings, threads < 1 or a
// folder that does not fit, std::runtime_error for a file that cannot be written. A case that
// fails does not throw: it is recorded.
void runCampaign(const CampaignSettings& settings, const std::filesystem::path& folder, bool resume,
                 const MpiSession& session, int threads);

// Runs case index alone into folder/case-<index>/ with its record (SSD and CSV) kept, and for a
// closed-loop case its open loop too; writes case.json there (the plant, the result, the
// attenuation) and prints the result. Throws std::invalid_argument for bad settings.
void runSingleCase(const CampaignSettings& settings, const std::filesystem::path& folder, std::size_t index);

}  // namespace avcosim::campaign
