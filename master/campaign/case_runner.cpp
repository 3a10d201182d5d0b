#include "master/campaign/case_runner.hpp"

#include "core/adaptive/study_sample_rate.hpp"
#include "core/plant/structure_loader.hpp"
#include "core/signal/metrics.hpp"
#include "master/campaign/case_seed.hpp"
#include "master/campaign/run_stability.hpp"
#include "master/studies/common/fmu_locator.hpp"
#include "master/studies/common/study_systems.hpp"
#include "master/studies/comparison/comparison_run.hpp"

#include <chrono>
#include <cmath>

namespace avcosim::campaign {

namespace {

constexpr double kFs = adaptive::studySampleRate;
constexpr double kH = 1.0 / kFs;

void removeRecord(const std::filesystem::path& folder, const std::string& tag) {
    std::error_code ignored;  // a file the failed run never wrote
    for (const char* extension : {".ssd", ".csv", ".notes.txt"}) std::filesystem::remove(folder / (tag + extension), ignored);
}

// A seed for a unit's Integer parameter (32 bits in FMI 2.0): the stream's top 31 bits.
std::uint64_t unitSeed(std::uint64_t seed, std::size_t plant, CaseStream stream) {
    return caseSeed(seed, plant, stream) >> 33;
}

std::filesystem::path created(std::filesystem::path folder) {
    std::filesystem::create_directories(folder);
    return folder;
}

}  // namespace

CaseRunner::CaseRunner(const CampaignSettings& settings, std::filesystem::path folder)
    : settings_(settings),
      folder_(created(std::move(folder))),
      nominal_(nominalPlant(plant::loadStructure(master::plantStructureFile("adaptive_study")))),
      contenders_(master::comparison::designContenders(folder_, comparison_design::WidebandWeights{}, 0.0)) {}

PlantSample CaseRunner::plant(std::size_t plantIndex) const {
    return samplePlant(nominal_, settings_.seed, plantIndex, settings_.springs);
}

master::comparison::DisturbanceCase CaseRunner::disturbance(const CaseKey& key) const {
    const auto periodic =
        master::comparison::periodicDisturbance(caseSeed(settings_.seed, key.plant, CaseStream::disturbanceTones));
    if (kDisturbances[key.disturbance] == "periodic") return periodic;
    return master::comparison::nonPeriodicDisturbance(
        unitSeed(settings_.seed, key.plant, CaseStream::disturbanceNoise), periodic.forceRms, kH);
}

CaseResult CaseRunner::run(std::size_t index, bool keepRecord) const {
    const auto start = std::chrono::steady_clock::now();
    CaseResult result;
    result.index = index;
    const std::string tag = "case" + std::to_string(index);
    try {
        const CaseKey key = caseKey(index);
        const master::comparison::ComparedController* controller =
            key.controller == kOpenLoop ? nullptr
            : kControllers[key.controller] == "hinf" ? &contenders_.robust
                                                     : &contenders_.adaptive;
        const master::SsdComponent plantUnit =
            master::plantUnit(plantSettings(plant(key.plant), static_cast<std::int64_t>(unitSeed(settings_.seed, key.plant, CaseStream::sensorNoise)), kH));
        const master::comparison::RunRecord record = master::comparison::runComparison(
            folder_, tag, disturbance(key), controller, settings_.stopTime, plantUnit);
        const master::Window window = scoredWindow(settings_);
        const StabilityVerdict verdict = judgeStability(record.am2, record.u, record.fs, window, kFs);
        result.status = verdict.stable ? CaseStatus::stable : CaseStatus::unstable;
        result.message = verdict.reason;
        if (std::isfinite(verdict.growth)) {
            const auto inWindow = [&](const std::vector<double>& x) { return master::inWindow(x, window, kFs); };
            const CaseFigures figures{signal::variance(inWindow(record.am2)), signal::rms(inWindow(record.fs)),
                                      signal::rms(inWindow(record.u)), verdict.growth};
            // A run that stays finite but overflows in the squares has no figures to give.
            if (std::isfinite(figures.residualVariance) && std::isfinite(figures.forceRms) &&
                std::isfinite(figures.commandRms))
                result.figures = figures;
        }
    } catch (const std::exception& e) {
        result.status = CaseStatus::failed;
        result.message = e.what();
    }
    if (!keepRecord) removeRecord(folder_, tag);
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

}  // namespace avcosim::campaign
