#include "core/robust_problem/design_record.hpp"

#include "core/lti/state_space_json.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <utility>

namespace avcosim::robust_problem {

namespace {

using nlohmann::ordered_json;

constexpr const char* kRecordFile = "designs.json";
// What differs between two runs of the same designs (the threads, every time), kept out of
// designs.json so that two runs give byte-identical designs and records.
constexpr const char* kRunFile = "design_run.json";
constexpr int kFormatVersion = 2;

// JSON has no infinity or NaN (an unstable loop's mu is infinite, an order not evaluated NaN):
// those go as strings, so that a figure reads back exactly.
ordered_json number(double v) {
    if (std::isfinite(v)) return v;
    return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
}

double number(const ordered_json& j) {
    if (j.is_number()) return j.get<double>();
    const std::string text = j.get<std::string>();
    if (text == "inf") return std::numeric_limits<double>::infinity();
    if (text == "-inf") return -std::numeric_limits<double>::infinity();
    if (text == "nan") return std::numeric_limits<double>::quiet_NaN();
    throw std::invalid_argument("not a number: \"" + text + "\"");
}

// Each enumeration by the name it has in the file.
template <typename Enum, std::size_t N>
using Names = std::array<std::pair<Enum, const char*>, N>;

constexpr Names<AccelerationModel, 2> kModels{{{AccelerationModel::Study, "study"},
                                               {AccelerationModel::WithForceTerms, "with_force_terms"}}};
constexpr Names<robust::DkMethod, 4> kMethods{{{robust::DkMethod::ComplexMu, "complex_mu"},
                                               {robust::DkMethod::ComplexMuRepeatedScalars, "complex_mu_repeated_scalars"},
                                               {robust::DkMethod::MixedMuDG, "mixed_mu_dg"},
                                               {robust::DkMethod::WeightedTowardsMixedMu, "weighted_towards_mixed_mu"}}};
constexpr Names<ReductionSweep, 2> kSweeps{{{ReductionSweep::EveryOrder, "every_order"},
                                            {ReductionSweep::UpToSmallestRobust, "up_to_smallest_robust"}}};

template <typename Enum, std::size_t N>
const char* nameOf(Enum value, const Names<Enum, N>& names) {
    for (const auto& [v, name] : names)
        if (v == value) return name;
    throw std::logic_error("design record: an enumeration value has no name");
}

template <typename Enum, std::size_t N>
Enum valueOf(const ordered_json& j, const Names<Enum, N>& names) {
    const std::string text = j.get<std::string>();
    for (const auto& [v, name] : names)
        if (text == name) return v;
    throw std::invalid_argument("unknown value \"" + text + "\"");
}

ordered_json optionalOrder(const std::optional<int>& order) { return order ? ordered_json(*order) : ordered_json(); }

std::optional<int> optionalOrder(const ordered_json& j) {
    return j.is_null() ? std::nullopt : std::optional(j.get<int>());
}

ordered_json hinfToJson(const HinfDesign& h) {
    const auto& s = h.synthesis;
    return {{"gamma", number(s.gamma)},
            {"gamma_infeasible_below", number(s.gammaLowerBound)},
            {"closed_loop_hinf_ab13dd", number(s.closedLoopNormAb13dd)},
            {"closed_loop_hinf_sweep", number(s.closedLoopNormSweep)},
            {"peak_frequency", number(s.peakFrequency)},
            {"sb10fd_calls", s.iterations},
            {"regularization", s.regularization}};
}

void hinfFromJson(const ordered_json& j, HinfDesign& h) {
    auto& s = h.synthesis;
    s.gamma = number(j.at("gamma"));
    s.gammaLowerBound = number(j.at("gamma_infeasible_below"));
    s.closedLoopNormAb13dd = number(j.at("closed_loop_hinf_ab13dd"));
    s.closedLoopNormSweep = number(j.at("closed_loop_hinf_sweep"));
    s.peakFrequency = number(j.at("peak_frequency"));
    s.iterations = j.at("sb10fd_calls").get<int>();
    s.regularization = j.at("regularization").get<std::string>();
}

ordered_json dkStepToJson(const robust::DkIterationLog& step) {
    return {{"iteration", step.iteration},
            {"mu_complex", number(step.muPeak)},
            {"mu_frequency", number(step.muPeakFrequency)},
            {"mu_mixed", number(step.mixedMuPeak)},
            {"gamma", number(step.gamma)},
            {"order", step.controllerOrder},
            {"scaling_orders", step.scalingOrders},
            {"scaling_fit_error", number(step.scalingFitError)},
            {"stable", step.closedLoopStable}};
}

robust::DkIterationLog dkStepFromJson(const ordered_json& j) {
    return {.iteration = j.at("iteration").get<int>(),
            .muPeak = number(j.at("mu_complex")),
            .muPeakFrequency = number(j.at("mu_frequency")),
            .mixedMuPeak = number(j.at("mu_mixed")),
            .gamma = number(j.at("gamma")),
            .controllerOrder = j.at("order").get<int>(),
            .scalingOrders = j.at("scaling_orders").get<std::vector<int>>(),
            .scalingFitError = number(j.at("scaling_fit_error")),
            .closedLoopStable = j.at("stable").get<bool>()};
}

ordered_json dkRunToJson(const DkRun& run) {
    ordered_json log = ordered_json::array();
    for (const auto& step : run.result.log) log.push_back(dkStepToJson(step));
    return {{"key", run.key},           {"unit", run.unitName},
            {"log_file", run.logFile},  {"model", nameOf(run.model, kModels)},
            {"method", nameOf(run.method, kMethods)},
            {"failure", run.failure},
            {"stop_reason", run.result.stopReason}, {"log", log}};
}

DkRun dkRunFromJson(const ordered_json& j) {
    DkRun run{.key = j.at("key").get<std::string>(),
              .unitName = j.at("unit").get<std::string>(),
              .logFile = j.at("log_file").get<std::string>(),
              .model = valueOf(j.at("model"), kModels),
              .method = valueOf(j.at("method"), kMethods),
              .failure = j.at("failure").get<std::string>()};
    run.result.stopReason = j.at("stop_reason").get<std::string>();
    for (const auto& step : j.at("log")) run.result.log.push_back(dkStepFromJson(step));
    return run;
}

ordered_json reductionToJson(const ReducedDesign& r) {
    ordered_json points = ordered_json::array();
    for (const auto& p : r.curve.points)
        points.push_back({{"order", p.order}, {"mu_upper", number(p.muUpper)}, {"stable", p.stable},
                          {"mu_upper_full_scalings", number(p.muUpperFullScalings)}});
    return {{"key", r.key},
            {"unit", r.unitName},
            {"of", r.of},
            {"curve_file", r.curveFile},
            {"model", nameOf(r.model, kModels)},
            {"sweep", nameOf(r.sweep, kSweeps)},
            {"order", r.order},
            {"choice", r.choice},
            {"smallest_robust_order", optionalOrder(r.curve.smallestRobustOrder)},
            {"smallest_robust_order_full_scalings", optionalOrder(r.curve.smallestRobustOrderFullScalings)},
            {"curve", points}};
}

ReducedDesign reductionFromJson(const ordered_json& j) {
    ReducedDesign r{.key = j.at("key").get<std::string>(),
                    .unitName = j.at("unit").get<std::string>(),
                    .of = j.at("of").get<std::string>(),
                    .curveFile = j.at("curve_file").get<std::string>(),
                    .model = valueOf(j.at("model"), kModels),
                    .sweep = valueOf(j.at("sweep"), kSweeps),
                    .curve = {},
                    .order = j.at("order").get<int>(),
                    .choice = j.at("choice").get<std::string>()};
    r.curve.smallestRobustOrder = optionalOrder(j.at("smallest_robust_order"));
    r.curve.smallestRobustOrderFullScalings = optionalOrder(j.at("smallest_robust_order_full_scalings"));
    for (const auto& p : j.at("curve"))
        r.curve.points.push_back({.order = p.at("order").get<int>(),
                                  .muUpper = number(p.at("mu_upper")),
                                  .stable = p.at("stable").get<bool>(),
                                  .muUpperFullScalings = number(p.at("mu_upper_full_scalings"))});
    return r;
}

ordered_json librariesToJson(const robust::NumericalLibraries& l) {
    return {{"blas", l.blas},     {"lapack", l.lapack}, {"slicot", l.slicot},
            {"dsdp", l.dsdp},     {"libm", l.libm},     {"cpu_fma_and_avx2", l.fmaAndAvx2}};
}

robust::NumericalLibraries librariesFromJson(const ordered_json& j) {
    return {.blas = j.at("blas").get<std::string>(),
            .lapack = j.at("lapack").get<std::string>(),
            .slicot = j.at("slicot").get<std::string>(),
            .dsdp = j.at("dsdp").get<std::string>(),
            .libm = j.at("libm").get<std::string>(),
            .fmaAndAvx2 = j.at("cpu_fma_and_avx2").get<bool>()};
}

ordered_json runToJson(const RobustDesigns& d) {
    ordered_json dkRuns = ordered_json::object(), controllers = ordered_json::object();
    for (const auto& run : d.dkRuns) {
        ordered_json steps = ordered_json::array();
        for (const auto& step : run.result.log) steps.push_back(number(step.seconds));
        dkRuns[run.key] = {{"seconds", number(run.seconds)}, {"step_seconds", steps}};
    }
    for (const auto& c : d.controllers) controllers[c.key] = number(c.seconds);
    return {{"format_version", kFormatVersion}, {"threads", d.threads},       {"hinf_seconds", number(d.hinf.seconds)},
            {"dk_runs", dkRuns},               {"controller_seconds", controllers}};
}

// The times and threads of the designs already read from designs.json.
void runFromJson(const ordered_json& j, RobustDesigns& d) {
    d.threads = j.at("threads").get<std::size_t>();
    d.hinf.seconds = number(j.at("hinf_seconds"));
    for (auto& run : d.dkRuns) {
        const ordered_json& times = j.at("dk_runs").at(run.key);
        run.seconds = number(times.at("seconds"));
        const ordered_json& steps = times.at("step_seconds");
        if (steps.size() != run.result.log.size())
            throw std::invalid_argument("DK run \"" + run.key + "\" has " + std::to_string(steps.size()) +
                                        " step times for " + std::to_string(run.result.log.size()) + " steps");
        for (std::size_t i = 0; i < steps.size(); ++i) run.result.log[i].seconds = number(steps[i]);
    }
    for (auto& c : d.controllers) c.seconds = number(j.at("controller_seconds").at(c.key));
}

void writeJsonFile(const ordered_json& j, const std::filesystem::path& file) {
    std::ofstream out(file);
    out << j.dump(2) << '\n';
    if (!out) throw std::runtime_error("cannot write " + file.string());
}

// Parses file, checks its format version and hands it to read; errors name the file.
template <typename Read>
void readJsonFile(const std::filesystem::path& file, const Read& read) {
    std::ifstream in(file);
    if (!in) throw std::runtime_error("cannot read the robust designs' record " + file.string());
    try {
        const ordered_json j = ordered_json::parse(in);
        if (j.at("format_version").get<int>() != kFormatVersion)
            throw std::invalid_argument("format_version " + j.at("format_version").dump() + ", expected " +
                                        std::to_string(kFormatVersion));
        read(j);
    } catch (const nlohmann::json::exception& e) {
        throw std::invalid_argument(file.string() + ": " + e.what());
    } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(file.string() + ": " + e.what());
    }
}

std::string controllerFile(const StudyController& c) { return c.key + ".json"; }

}  // namespace

void writeDesignRecord(const RobustDesigns& designs, const std::filesystem::path& folder) {
    std::filesystem::create_directories(folder);
    ordered_json record{{"format_version", kFormatVersion},
                        {"numerical_libraries", librariesToJson(designs.libraries)},
                        {"hinf", hinfToJson(designs.hinf)}};
    record["dk_runs"] = ordered_json::array();
    for (const auto& run : designs.dkRuns) record["dk_runs"].push_back(dkRunToJson(run));
    record["reductions"] = ordered_json::array();
    for (const auto& r : designs.reductions) record["reductions"].push_back(reductionToJson(r));
    record["controllers"] = ordered_json::array();
    for (const auto& c : designs.controllers) {
        lti::writeStateSpaceJson(c.controller, folder / controllerFile(c));
        record["controllers"].push_back({{"key", c.key}, {"title", c.title}, {"unit", c.unitName},
                                         {"file", controllerFile(c)}, {"model", nameOf(c.model, kModels)}});
    }
    writeJsonFile(record, folder / kRecordFile);
    writeJsonFile(runToJson(designs), folder / kRunFile);
}

RobustDesigns readDesignRecord(const std::filesystem::path& folder) {
    const std::filesystem::path file = folder / kRecordFile;
    RobustDesigns designs;
    readJsonFile(file, [&](const ordered_json& record) {
        designs.libraries = librariesFromJson(record.at("numerical_libraries"));
        hinfFromJson(record.at("hinf"), designs.hinf);
        for (const auto& run : record.at("dk_runs")) designs.dkRuns.push_back(dkRunFromJson(run));
        for (const auto& r : record.at("reductions")) designs.reductions.push_back(reductionFromJson(r));
        for (const auto& c : record.at("controllers"))
            designs.controllers.push_back({c.at("key").get<std::string>(), c.at("title").get<std::string>(),
                                           c.at("unit").get<std::string>(),
                                           lti::readStateSpaceJson(folder / c.at("file").get<std::string>()), 0.0,
                                           valueOf(c.at("model"), kModels)});
    });
    readJsonFile(folder / kRunFile, [&](const ordered_json& run) { runFromJson(run, designs); });
    const StudyController* hinf = designs.find("hinf");
    if (!hinf) throw std::invalid_argument(file.string() + ": no controller \"hinf\"");
    designs.hinf.controller = hinf->controller;
    return designs;
}

}  // namespace avcosim::robust_problem
