#include "master/campaign/campaign_command.hpp"

#include "master/campaign/campaign.hpp"
#include "master/campaign/mpi_session.hpp"

#include <iostream>

namespace avcosim::campaign {

void CampaignCommand::add(CLI::App& app) {
    command_ = app.add_subcommand(
        "campaign", "Monte-Carlo robustness campaign: the comparison's controllers on sampled plants, over MPI "
                    "ranks when started by mpirun");
    command_->add_option("--samples", settings_.samples, "number of sampled plants")->check(CLI::PositiveNumber);
    command_->add_option("--seed", settings_.seed, "seed of every random stream of the campaign");
    command_->add_option("--stop-time", settings_.stopTime, "length of every co-simulation in s (at least 1)");
    command_->add_option("--springs", springs_, "independent (each spring and damper its own k and b) or tied");
    command_->add_option("--output", output_, "campaign folder");
    command_->add_option("--threads", threads_, "threads per process, each running cases")
        ->check(CLI::PositiveNumber);
    command_->add_flag("--resume", resume_, "continue the campaign in the folder, skipping its finished cases");
    command_->add_option("--case", case_, "run this case alone (with its open loop), keeping its record");
}

int CampaignCommand::run() const {
    CampaignSettings settings = settings_;
    settings.springs = parseSpringSampling(springs_);
    const MpiSession session;
    try {
        if (case_) {
            if (session.rank() == 0) runSingleCase(settings, output_, *case_);
        } else {
            runCampaign(settings, output_, resume_, session, threads_);
        }
    } catch (const std::exception& e) {
        if (session.size() == 1) throw;
        std::cerr << "avcosim: error: rank " << session.rank() << ": " << e.what() << '\n';
        session.abort(1);
    }
    return 0;
}

}  // namespace avcosim::campaign
