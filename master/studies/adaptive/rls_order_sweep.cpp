#include "master/studies/adaptive/rls_order_sweep.hpp"

#include "core/adaptive/path_contribution.hpp"
#include "core/adaptive/rls_feedforward.hpp"
#include "master/studies/common/fir_response.hpp"

#include <algorithm>
#include <ctime>
#include <cstdio>
#include <random>
#include <stdexcept>

namespace avcosim::master::adaptive_study {

namespace {

// Samples each controller is timed over: 5 s of the study's rate, long enough for a steady
// figure, short enough for the square-root form at 500 taps (about 0.2 ms a sample).
constexpr std::size_t kTimedSamples = 8000;
// The chosen order: the smallest within this much of the sweep's best attenuation.
constexpr double kChoiceMarginDb = 1.0;

std::string number(double v, const char* format) {
    char text[32];
    std::snprintf(text, sizeof text, format, v);
    return text;
}

// This thread's processor time: the figure does not count the time other processes take the
// processor away (wall-clock time per sample grows with the machine's load).
double threadSeconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

adaptive::RlsFeedforward makeController(const ControlCase& c, const PathEstimates& estimates,
                                        adaptive::RlsAlgorithm algorithm) {
    return {{.order = c.length, .forgettingFactor = c.forgettingFactor,
             .initialInverseCovariance = c.initialInverseCovariance},
            estimates.secondary, estimates.coupling, algorithm};
}

// The controller alone, in seconds of processor time per sample. Its inputs are recorded first in
// a loop whose paths are the estimates themselves (with such a plant the rebuilt disturbance is
// the one fed in, so nothing runs away); a second controller then replays them, timed, and takes
// the same trajectory. The cost does not depend on the values, only on finite ones.
double controllerSecondsPerSample(const ControlCase& c, const PathEstimates& estimates,
                                  adaptive::RlsAlgorithm algorithm) {
    adaptive::RlsFeedforward recording = makeController(c, estimates, algorithm);
    adaptive::PathContribution secondary(estimates.secondary, "secondary-path estimate"),
        coupling(estimates.coupling, "coupling estimate");
    std::mt19937 rng(7);
    std::normal_distribution<double> normal;
    std::vector<double> references(kTimedSamples), errors(kTimedSamples);
    for (std::size_t n = 0; n < kTimedSamples; ++n) {
        const double disturbance = normal(rng);
        references[n] = disturbance + coupling.predicted();
        errors[n] = 0.5 * disturbance + secondary.predicted();
        const double u = recording.step(references[n], errors[n]);
        secondary.record(u);
        coupling.record(u);
    }
    adaptive::RlsFeedforward timed = makeController(c, estimates, algorithm);
    const double start = threadSeconds();
    for (std::size_t n = 0; n < kTimedSamples; ++n) timed.step(references[n], errors[n]);
    const double seconds = threadSeconds() - start;
    if (timed.status() != adaptive::FilterStatus::running)
        throw std::runtime_error("RLS order sweep: timing run of order " + std::to_string(c.length) +
                                 " stopped: " + timed.message());
    return seconds / double(kTimedSamples);
}

}  // namespace

ControlCase rlsAtOrder(const ControlCase& rls, std::size_t order, const std::string& key) {
    ControlCase c = rls;
    c.key = key;
    c.length = order;
    c.title = "RLS feedforward with feedback-coupling compensation, " + std::to_string(order);
    return c;
}

RlsOrderSweep sweepRlsOrders(const ControlCase& rls, const std::vector<std::size_t>& orders,
                             const PathEstimates& estimates, const std::function<SweepRun(const ControlCase&)>& run) {
    if (orders.empty()) throw std::invalid_argument("RLS order sweep: no order to sweep");
    RlsOrderSweep sweep;
    for (const std::size_t order : orders) {
        const ControlCase c = rlsAtOrder(rls, order, "rls_" + std::to_string(order));
        sweep.rows.push_back({order, run(c), controllerSecondsPerSample(c, estimates, adaptive::RlsAlgorithm::fast),
                              controllerSecondsPerSample(c, estimates, adaptive::RlsAlgorithm::squareRoot)});
    }
    double best = sweep.rows.front().run.attenuationDb;
    for (const auto& row : sweep.rows) best = std::max(best, row.run.attenuationDb);
    for (const auto& row : sweep.rows)
        if (row.run.attenuationDb >= best - kChoiceMarginDb) {
            sweep.chosenOrder = row.order;
            break;
        }
    return sweep;
}

nlohmann::ordered_json reportRlsOrderSweep(const std::filesystem::path& folder, StudyReport& report,
                                           const RlsOrderSweep& sweep) {
    const std::string csv = "rls_order_sweep.csv";
    std::vector<double> order, attenuation, bestFixed, convergence, fast, squareRoot;
    std::string table = "| order | attenuation | best fixed filter of that length | gap | time to 3 dB of final | "
                        "controller per sample, fast / square-root |\n|---:|---:|---:|---:|---:|---:|\n";
    nlohmann::ordered_json runs;
    for (const auto& row : sweep.rows) {
        order.push_back(double(row.order));
        attenuation.push_back(row.run.attenuationDb);
        bestFixed.push_back(row.run.bestFixedDb);
        convergence.push_back(row.run.timeTo3dB);
        fast.push_back(row.fastSecondsPerSample * 1e6);
        squareRoot.push_back(row.squareRootSecondsPerSample * 1e6);
        table += "| " + std::to_string(row.order) + (row.order == sweep.chosenOrder ? " (chosen)" : "") + " | " +
                 number(row.run.attenuationDb, "%.1f") + " dB | " + number(row.run.bestFixedDb, "%.1f") + " dB | " +
                 number(row.run.bestFixedDb - row.run.attenuationDb, "%.1f") + " dB | " +
                 (row.run.timeTo3dB < 0.0 ? std::string("never") : number(row.run.timeTo3dB, "%.1f") + " s") + " | " +
                 number(fast.back(), "%.2f") + " / " + number(squareRoot.back(), "%.1f") + " µs |\n";
        runs[std::to_string(row.order)] = row.run.metrics;
        runs[std::to_string(row.order)]["fast_seconds_per_sample"] = row.fastSecondsPerSample;
        runs[std::to_string(row.order)]["square_root_seconds_per_sample"] = row.squareRootSecondsPerSample;
    }
    writeColumns(folder / csv, "order", order,
                 {{"attenuation_db", attenuation},
                  {"best_fixed_filter_db", bestFixed},
                  {"time_to_3db_s", convergence},
                  {"fast_us_per_sample", fast},
                  {"square_root_us_per_sample", squareRoot}});
    report.addParagraph(
        "RLS order sweep on the continuous plant (" + csv + "; each run's record and windows in metrics.json under "
        "rls_order_sweep): the RLS row's settings at each order, its attenuation beside the best fixed filter of the "
        "same length, the time until the residual stays within 3 dB of its final variance, and the controller's own "
        "cost per sample (filtered reference, coupling compensation and fit; processor time over " +
        std::to_string(kTimedSamples) + " samples) with the fast transversal RLS and with the square-root RLS. The "
        "RLS row runs the smallest order within " + number(kChoiceMarginDb, "%g") +
        " dB of the sweep's best attenuation: " + std::to_string(sweep.chosenOrder) + " taps.\n\n" + table +
        "\nWhat holds the short filters below their best fixed filters: with lambda = 1 the prior ||w||^2 / p0 never "
        "fades, and 70 taps cancel the low tones only with weights of large norm, which it shrinks; at 140 taps the fit "
        "is sensitive to the secondary-path estimate. Both were measured in development loops over the 6400-tap "
        "responses: at 70 taps the least-squares fit of that loop's data with p0 = 1e6 instead of 1 comes within 0.1 dB "
        "of the bound; at 140 taps the loop comes within 3 dB of it given the exact secondary response, and stays 13 "
        "dB short given that response cut at 1600 taps. From 300 taps on the filter needs "
        "no such weights and both effects vanish.");
    const double lowest = order.front(), highest = order.back();
    report.addPlot({"rls_order_sweep.png", "RLS on the continuous plant: attenuation against the order",
                    "attenuation [dB]",
                    {{csv, "attenuation_db", "RLS (fast form)"}, {csv, "best_fixed_filter_db", "best fixed filter"}},
                    lowest, highest, "filter order [taps]"});
    report.addPlot({"rls_order_cost.png", "RLS controller: cost per sample against the order", "time per sample [µs]",
                    {{csv, "fast_us_per_sample", "fast transversal RLS"},
                     {csv, "square_root_us_per_sample", "square-root RLS"}},
                    lowest, highest, "filter order [taps]", false, true});
    return {{"csv", csv}, {"chosen_order", sweep.chosenOrder}, {"choice_margin_db", kChoiceMarginDb}, {"runs", runs}};
}

}  // namespace avcosim::master::adaptive_study
