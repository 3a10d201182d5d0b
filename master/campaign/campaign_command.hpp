// The `avcosim campaign` subcommand: its options, and running the campaign (or one case of it)
// under MPI. An error on one rank of a job of several ends the whole job (no rank waits forever
// for another that stopped); in one process it propagates to the CLI's error report.
#pragma once

#include "master/campaign/campaign_settings.hpp"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace avcosim::campaign {

class CampaignCommand {
public:
    // Adds the subcommand and its options to app.
    void add(CLI::App& app);
    // True when the command line chose it.
    bool chosen() const { return command_ && *command_; }
    // Runs it; returns the exit code.
    int run() const;

private:
    CLI::App* command_ = nullptr;
    CampaignSettings settings_;
    std::string springs_ = "independent";
    std::string output_ = "results/campaign";
    bool resume_ = false;
    int threads_ = 1;
    std::optional<std::size_t> case_;
};

}  // namespace avcosim::campaign
