#include "master/campaign/campaign_outputs.hpp"

#include "master/campaign/campaign_cases.hpp"
#include "master/campaign/controller_statistics.hpp"
#include "master/campaign/run_stability.hpp"
#include "master/studies/common/fir_response.hpp"
#include "master/studies/common/gnuplot_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace avcosim::campaign {

namespace {

std::ofstream openForWriting(const std::filesystem::path& file) {
    std::ofstream out(file);
    if (!out) throw std::runtime_error("cannot write " + file.string());
    return out;
}

std::string format(double v, const char* f = "%.1f") {
    char text[48];
    std::snprintf(text, sizeof text, f, v);
    return text;
}

std::string seriesName(const ControllerStatistics& s) {
    return std::string(kControllers[s.controller]) + "_" + std::string(kDisturbances[s.disturbance]);
}

nlohmann::ordered_json distributionJson(const std::optional<Distribution>& d) {
    if (!d) return nullptr;
    return {{"median", d->median}, {"p5", d->p5}, {"p95", d->p95}, {"min", d->min}, {"max", d->max}};
}

nlohmann::ordered_json rangesJson(const PlantSample& nominal) {
    return {{"nominal", toJson(nominal)},
            {"relative_half_width",
             {{"k", kRanges.stiffness}, {"b", kRanges.damping}, {"m", kRanges.mass},
              {"actuatorGain", kRanges.actuatorGain}, {"actuatorPole", kRanges.actuatorPole}}},
            {"delay_samples", {0, kRanges.maxDelaySamples}},
            {"distribution", "uniform"}};
}

nlohmann::ordered_json statisticsJson(const CampaignRecord& record, const ControllerStatistics& s) {
    const CaseResult& worst = record.results[s.worstCase];
    const CaseKey key = caseKey(s.worstCase);
    const auto optional = [](const std::optional<double>& v) { return v ? nlohmann::ordered_json(*v) : nullptr; };
    return {{"controller", kControllers[s.controller]},
            {"disturbance", kDisturbances[s.disturbance]},
            {"plants", s.plants},
            {"stable", s.stable},
            {"unstable", s.unstable},
            {"failed", s.failed},
            {"stable_fraction", double(s.stable) / double(s.plants)},
            {"attenuation_plants", s.attenuationDb.size()},
            {"attenuation_db", distributionJson(s.attenuation)},
            {"force_rms_n", distributionJson(s.forceRms)},
            {"worst",
             {{"case", s.worstCase},
              {"plant", key.plant},
              {"status", caseStatusName(worst.status)},
              {"attenuation_db", optional(s.worstAttenuationDb)},
              {"message", worst.message},
              {"parameters", toJson(record.plants[key.plant])},
              {"rerun", rerunCommand(record.settings, s.worstCase)}}}};
}

// A unit's error carries its log lines: one line for a table row or a list item.
std::string oneLine(std::string text) {
    std::replace(text.begin(), text.end(), '\n', ' ');
    return text;
}

std::string csvQuoted(const std::string& text) {
    std::string q = "\"";
    for (const char ch : oneLine(text)) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    return q + "\"";
}

void writeCasesCsv(const std::filesystem::path& file, const std::vector<PlantSample>& plants,
                   const std::vector<CaseResult>& results) {
    auto out = openForWriting(file);
    const nlohmann::ordered_json parameterNames = toJson(plants.front());
    out << "case,plant,disturbance,controller,status,attenuation_db,residual_variance,force_rms,command_rms,growth,"
           "seconds";
    for (const auto& [name, value] : parameterNames.items()) out << ',' << name;
    out << ",message\n";
    const auto number = [](double v) { return format(v, "%.10g"); };
    for (const CaseResult& r : results) {
        const CaseKey key = caseKey(r.index);
        const auto attenuation = key.controller == kOpenLoop ? std::nullopt : attenuationDb(results, r.index);
        out << r.index << ',' << key.plant << ',' << kDisturbances[key.disturbance] << ','
            << kControllers[key.controller] << ',' << caseStatusName(r.status) << ','
            << (attenuation ? number(*attenuation) : "") << ',';
        if (r.figures)
            out << number(r.figures->residualVariance) << ',' << number(r.figures->forceRms) << ','
                << number(r.figures->commandRms) << ',' << number(r.figures->growth);
        else
            out << ",,,";
        out << ',' << number(r.seconds);
        const nlohmann::ordered_json parameters = toJson(plants[key.plant]);
        for (const auto& [name, value] : parameters.items()) out << ',' << number(value.get<double>());
        out << ',' << csvQuoted(r.message) << '\n';
    }
}

// The CDF files and plot; returns the plot's line for summary.md.
std::string writeCdfPlot(const std::filesystem::path& folder, const std::vector<ControllerStatistics>& statistics) {
    master::TimePlot plot{folder / "attenuation_cdf.png", "attenuation of am2 over the sampled plants (CDF)",
                          "fraction of plants"};
    plot.xLabel = "attenuation against the open loop [dB]";
    for (const ControllerStatistics& s : statistics) {
        if (s.attenuationDb.empty()) continue;
        // The empirical CDF as a staircase: each value steps the fraction up by one plant.
        std::vector<double> attenuation, fraction;
        for (std::size_t i = 0; i < s.attenuationDb.size(); ++i) {
            attenuation.insert(attenuation.end(), 2, s.attenuationDb[i]);
            fraction.push_back(double(i) / double(s.plants));
            fraction.push_back(double(i + 1) / double(s.plants));
        }
        const auto csv = folder / ("attenuation_cdf_" + seriesName(s) + ".csv");
        master::writeColumns(csv, "attenuation_db", attenuation, {{"fraction", fraction}});
        plot.series.push_back({csv, "fraction", seriesName(s)});
    }
    if (plot.series.empty()) return "No plot: no controller has an attenuation on any plant.";
    if (const auto failure = master::drawTimePlot(plot)) return "attenuation_cdf.png not drawn: " + *failure;
    return "![attenuation CDFs](attenuation_cdf.png)\n\nEach curve rises to the fraction of plants with both runs "
           "stable; attenuation_cdf_<controller>_<disturbance>.csv holds its points.";
}

// One scatter per sampled parameter, attenuation against the parameter's value, in
// attenuation_vs/ (the CSV, one row per plant with NaN where a plant has no attenuation, and the
// PNG); returns the lines for summary.md.
std::string writeParameterPlots(const std::filesystem::path& folder, const CampaignRecord& record,
                                const std::vector<ControllerStatistics>& statistics) {
    const auto subfolder = folder / "attenuation_vs";
    std::filesystem::create_directories(subfolder);
    std::vector<nlohmann::ordered_json> parameters;
    for (const PlantSample& p : record.plants) parameters.push_back(toJson(p));
    const nlohmann::ordered_json nominal = toJson(record.nominal);
    std::vector<master::TimePlot> plots;
    std::string lines;
    for (const auto& [name, nominalValue] : nominal.items()) {
        std::vector<double> values;
        for (const auto& p : parameters) values.push_back(p.at(name).get<double>());
        std::vector<std::pair<std::string, std::vector<double>>> columns;
        for (const ControllerStatistics& s : statistics) {
            std::vector<double> attenuation;
            for (std::size_t p = 0; p < record.plants.size(); ++p) {
                const std::size_t index = (p * kDisturbances.size() + s.disturbance) * kControllers.size() + s.controller;
                attenuation.push_back(attenuationDb(record.results, index).value_or(std::nan("")));
            }
            columns.push_back({seriesName(s), std::move(attenuation)});
        }
        const auto csv = subfolder / (name + ".csv");
        master::writeColumns(csv, name, values, columns);
        master::TimePlot plot{subfolder / (name + ".png"), "attenuation of am2 against " + name, "attenuation [dB]"};
        plot.xLabel = name + " (nominal " + format(nominalValue.get<double>(), "%g") + ")";
        plot.points = true;
        for (const auto& [series, values] : columns) plot.series.push_back({csv, series, series});
        plots.push_back(std::move(plot));
        lines += "- [" + name + "](attenuation_vs/" + name + ".png)\n";
    }
    const std::string intro = "Attenuation against each sampled parameter (a dot per plant with both runs stable):\n\n";
    if (const auto failure = master::drawTimePlots(plots)) return intro + "Not drawn: " + *failure + "\n";
    return intro + lines;
}

void writeSummary(const std::filesystem::path& folder, const CampaignRecord& record,
                  const std::vector<ControllerStatistics>& statistics, const CampaignThroughput& throughput) {
    const CampaignSettings& settings = record.settings;
    const std::vector<CaseResult>& results = record.results;
    auto md = openForWriting(folder / "summary.md");
    const master::Window window = scoredWindow(settings);
    md << "# Campaign: the comparison's controllers on " << settings.samples << " sampled plants\n\n"
       << "Seed " << settings.seed << ", springs " << springSamplingName(settings.springs) << ", every case "
       << format(settings.stopTime, "%g") << " s at 1600 Hz, figures over " << format(window.from, "%g") << "-"
       << format(window.to, "%g") << " s. Uniform ranges around the adaptive-study structure: k +-"
       << format(100 * kRanges.stiffness, "%g") << " %, b +-" << format(100 * kRanges.damping, "%g") << " %, masses +-"
       << format(100 * kRanges.mass, "%g") << " %, actuator gain +-" << format(100 * kRanges.actuatorGain, "%g")
       << " % and pole +-" << format(100 * kRanges.actuatorPole, "%g") << " %, input delay 0 to "
       << kRanges.maxDelaySamples << " sample. Stable: the run ended without error, every value finite, and the RMS "
       << "of am2 over the window's second half at most " << format(kGrowthLimit, "%g")
       << " times that over its first half. Attenuation: 10 log10(var "
       << "open / var closed) of am2 against the open loop of the same plant, disturbance and sensor noise, over the "
       << "plants where both runs are stable.\n\n"
       << "| controller | disturbance | stable | unstable | failed | attenuation median [5th, 95th pct] | "
          "RMS force median [95th pct] | worst plant (case) |\n|---|---|---:|---:|---:|---:|---:|---|\n";
    for (const ControllerStatistics& s : statistics) {
        md << "| " << kControllers[s.controller] << " | " << kDisturbances[s.disturbance] << " | " << s.stable << "/"
           << s.plants << " | " << s.unstable << " | " << s.failed << " | ";
        if (s.attenuation)
            md << format(s.attenuation->median) << " dB [" << format(s.attenuation->p5) << ", "
               << format(s.attenuation->p95) << "] | " << format(s.forceRms->median, "%.3g") << " N ["
               << format(s.forceRms->p95, "%.3g") << "] | ";
        else
            md << "– | – | ";
        const CaseResult& worst = results[s.worstCase];
        md << "plant " << caseKey(s.worstCase).plant << " (case " << s.worstCase << "): " << caseStatusName(worst.status)
           << (s.worstAttenuationDb ? ", " + format(*s.worstAttenuationDb) + " dB" : std::string()) << " |\n";
    }
    md << "\nEach worst plant's parameters and the command that re-runs it are in campaign.json (`worst`).\n\n";
    std::size_t listed = 0, failed = 0;
    for (const CaseResult& r : results) {
        if (r.status == CaseStatus::stable) continue;
        if (r.status == CaseStatus::failed) ++failed;
        if (listed++ == 0) md << "Cases not stable (up to 20):\n\n";
        if (listed <= 20) {
            const CaseKey key = caseKey(r.index);
            md << "- case " << r.index << " (plant " << key.plant << ", " << kDisturbances[key.disturbance] << ", "
               << kControllers[key.controller] << "): " << caseStatusName(r.status) << ": " << oneLine(r.message) << "\n";
        }
    }
    if (listed) md << "\n" << listed << " cases not stable, " << failed << " of them failed.\n\n";
    md << writeCdfPlot(folder, statistics) << "\n\n" << writeParameterPlots(folder, record, statistics) << "\n";
    md << "This run: " << throughput.casesRun << " cases on " << throughput.processes << " process"
       << (throughput.processes == 1 ? "" : "es") << " in " << format(throughput.seconds, "%.1f") << " s ("
       << format(throughput.seconds > 0 ? double(throughput.casesRun) / throughput.seconds : 0.0, "%.2f")
       << " cases/s); cases.csv gives each case's own time.\n";
}

}  // namespace

std::string rerunCommand(const CampaignSettings& settings, std::size_t caseIndex) {
    return "avcosim campaign --seed " + std::to_string(settings.seed) + " --stop-time " +
           format(settings.stopTime, "%.17g") + " --springs " + springSamplingName(settings.springs) + " --case " +
           std::to_string(caseIndex);
}

nlohmann::ordered_json campaignJson(const CampaignRecord& record) {
    nlohmann::ordered_json j;
    j["settings"] = toJson(record.settings);
    j["ranges"] = rangesJson(record.nominal);
    j["controllers"] = kControllers;
    j["disturbances"] = kDisturbances;
    j["statistics"] = nlohmann::ordered_json::array();
    for (const ControllerStatistics& s : controllerStatistics(record.results))
        j["statistics"].push_back(statisticsJson(record, s));
    j["plants"] = nlohmann::ordered_json::array();
    for (const PlantSample& p : record.plants) j["plants"].push_back(toJson(p));
    j["cases"] = nlohmann::ordered_json::array();
    for (const CaseResult& r : record.results) {
        auto c = toJson(r, false);
        const CaseKey key = caseKey(r.index);
        c["plant"] = key.plant;
        c["disturbance"] = kDisturbances[key.disturbance];
        c["controller"] = kControllers[key.controller];
        j["cases"].push_back(std::move(c));
    }
    return j;
}

void writeCampaignOutputs(const std::filesystem::path& folder, const CampaignRecord& record,
                          const CampaignThroughput& throughput) {
    openForWriting(folder / "campaign.json") << campaignJson(record).dump(2) << '\n';
    writeCasesCsv(folder / "cases.csv", record.plants, record.results);
    writeSummary(folder, record, controllerStatistics(record.results), throughput);
}

}  // namespace avcosim::campaign
