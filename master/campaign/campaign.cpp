#include "master/campaign/campaign.hpp"

#include "master/campaign/campaign_cases.hpp"
#include "master/campaign/campaign_outputs.hpp"
#include "master/campaign/campaign_progress.hpp"
#include "master/campaign/case_runner.hpp"
#include "master/campaign/controller_statistics.hpp"
#include "master/campaign/results_log.hpp"

#include <atomic>
#include <chrono>
#include <exception>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace avcosim::campaign {

namespace {

constexpr const char* kSettingsFile = "campaign-settings.json";

// What an earlier run left, checked against this run before anything is written.
FinishedCases earlierCases(const CampaignSettings& settings, const std::filesystem::path& folder, bool resume) {
    const auto settingsFile = folder / kSettingsFile;
    if (!resume) {
        if (hasResultsFiles(folder))
            throw std::invalid_argument(folder.string() +
                                        " already holds campaign results: give --resume to continue that campaign, "
                                        "or another --output");
        return {};
    }
    std::ifstream in(settingsFile);
    if (!in)
        throw std::invalid_argument("--resume: " + settingsFile.string() + " not found (no campaign was started there)");
    const CampaignSettings earlier = campaignSettingsFromJson(nlohmann::json::parse(in));
    if (!(earlier == settings))
        throw std::invalid_argument("--resume: the campaign in " + folder.string() + " has the settings " +
                                    toJson(earlier).dump() + ", this run " + toJson(settings).dump());
    return readFinishedCases(folder, caseCount(settings.samples));
}

void writeSettings(const CampaignSettings& settings, const std::filesystem::path& folder) {
    std::filesystem::create_directories(folder);
    const auto file = folder / kSettingsFile;
    std::ofstream out(file);
    if (!(out << toJson(settings).dump(2) << '\n')) throw std::runtime_error("cannot write " + file.string());
}

// Every case's result, in order, from what an earlier run finished and the lines gathered now.
std::vector<CaseResult> allResults(FinishedCases finished, const std::vector<std::string>& gathered, std::size_t total) {
    for (const std::string& text : gathered) {
        std::istringstream lines(text);
        for (std::string line; std::getline(lines, line);) {
            CaseResult r = caseResultFromJson(nlohmann::json::parse(line));
            finished.byIndex.try_emplace(r.index, std::move(r));
        }
    }
    std::vector<CaseResult> results;
    for (auto& [index, result] : finished.byIndex) results.push_back(std::move(result));
    if (results.size() != total)
        throw std::runtime_error("the campaign gathered " + std::to_string(results.size()) + " of " +
                                 std::to_string(total) + " cases");
    return results;
}

// Runs the cases on `threads` threads, each taking the next case no thread has taken; every
// result is appended to the log as it ends. Returns the results' lines (in the order they
// ended). Throws what the log throws, once every thread has stopped.
std::string runCases(const CaseRunner& runner, const std::vector<std::size_t>& cases, int threads, ResultsLog& log,
                     CampaignProgress& progress) {
    std::atomic<std::size_t> next{0};
    std::mutex recording;  // the log, the lines, the progress
    std::string lines;
    std::exception_ptr error;
    const auto work = [&] {
        for (std::size_t k = next++; k < cases.size(); k = next++) {
            const CaseResult result = runner.run(cases[k], false);
            const std::lock_guard lock(recording);
            try {
                log.append(result);
            } catch (...) {
                if (!error) error = std::current_exception();
                next = cases.size();  // a result that cannot be kept stops the run
                return;
            }
            lines += toJson(result, true).dump() + "\n";
            progress.caseDone();
        }
    };
    {
        std::vector<std::jthread> pool;
        for (int t = 1; t < threads; ++t) pool.emplace_back(work);
        work();
    }
    if (error) std::rethrow_exception(error);
    return lines;
}

}  // namespace

void runCampaign(const CampaignSettings& settings, const std::filesystem::path& folder, bool resume,
                 const MpiSession& session, int threads) {
    settings.validate();
    if (threads < 1) throw std::invalid_argument("--threads must be at least 1");
    const std::size_t total = caseCount(settings.samples);
    // Every rank reads what is there before rank 0 writes anything.
    FinishedCases finished = earlierCases(settings, folder, resume);
    session.barrier();
    if (session.rank() == 0 && !resume) writeSettings(settings, folder);
    session.barrier();

    std::vector<std::size_t> mine;
    for (std::size_t i = 0, remaining = 0; i < total; ++i)
        if (!finished.byIndex.contains(i) && remaining++ % std::size_t(session.size()) == std::size_t(session.rank()))
            mine.push_back(i);
    if (session.rank() == 0 && resume)
        std::cerr << "campaign: resuming: " << finished.byIndex.size() << " of " << total << " cases already done"
                  << (finished.skippedLines ? ", " + std::to_string(finished.skippedLines) + " partial lines skipped"
                                            : std::string())
                  << '\n';

    const auto start = std::chrono::steady_clock::now();
    const CaseRunner runner(settings, folder / "work" / ("rank" + std::to_string(session.rank())));
    ResultsLog log(folder, session.rank());
    CampaignProgress progress(mine.size(), session.size() == 1 ? std::string("campaign")
                                                               : "campaign rank " + std::to_string(session.rank()) +
                                                                     "/" + std::to_string(session.size()));
    const std::string lines = runCases(runner, mine, threads, log, progress);
    progress.finish();
    const std::vector<std::string> gathered = session.gatherToRoot(lines);
    if (session.rank() != 0) return;

    const std::size_t ranNow = total - finished.byIndex.size();
    CampaignRecord record{settings, {}, {}, allResults(std::move(finished), gathered, total)};
    record.nominal = runner.nominal();
    for (std::size_t p = 0; p < settings.samples; ++p) record.plants.push_back(runner.plant(p));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    writeCampaignOutputs(folder, record, {session.size(), ranNow, seconds});
    std::size_t counts[3] = {0, 0, 0};
    for (const CaseResult& r : record.results) ++counts[static_cast<int>(r.status)];
    std::cout << "campaign: " << total << " cases (" << counts[0] << " stable, " << counts[1] << " unstable, "
              << counts[2] << " failed) written to " << (folder / "campaign.json").string() << '\n';
}

void runSingleCase(const CampaignSettings& settings, const std::filesystem::path& folder, std::size_t index) {
    settings.validate();
    const auto caseFolder = folder / ("case-" + std::to_string(index));
    const CaseRunner runner(settings, caseFolder);
    const CaseKey key = caseKey(index);
    const CaseResult result = runner.run(index, true);
    nlohmann::ordered_json j{{"settings", toJson(settings)},
                             {"case", index},
                             {"plant", key.plant},
                             {"disturbance", kDisturbances[key.disturbance]},
                             {"controller", kControllers[key.controller]},
                             {"parameters", toJson(runner.plant(key.plant))},
                             {"result", toJson(result, true)}};
    std::cout << "case " << index << " (plant " << key.plant << ", " << kDisturbances[key.disturbance] << ", "
              << kControllers[key.controller] << "): " << caseStatusName(result.status)
              << (result.message.empty() ? "" : ": " + result.message) << '\n';
    if (key.controller != kOpenLoop) {
        const CaseResult open = runner.run(openLoopCase(key), true);
        j["open_loop"] = toJson(open, true);
        const auto attenuation = attenuationDb(open, result);
        j["attenuation_db"] = attenuation ? nlohmann::ordered_json(*attenuation) : nullptr;
        std::cout << "open loop (case " << open.index << "): " << caseStatusName(open.status)
                  << (attenuation ? ", attenuation " + std::to_string(*attenuation) + " dB" : std::string()) << '\n';
    }
    const auto file = caseFolder / "case.json";
    std::ofstream out(file);
    if (!(out << j.dump(2) << '\n')) throw std::runtime_error("cannot write " + file.string());
    std::cout << "case " << index << " written to " << caseFolder.string() << '\n';
}

}  // namespace avcosim::campaign
