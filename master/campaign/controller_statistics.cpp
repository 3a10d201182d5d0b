#include "master/campaign/controller_statistics.hpp"

#include "core/signal/metrics.hpp"
#include "master/campaign/campaign_cases.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace avcosim::campaign {

namespace {

Distribution distribution(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return {quantile(values, 0.5), quantile(values, 0.05), quantile(values, 0.95), values.front(), values.back()};
}

bool isStable(const CaseResult& r) { return r.status == CaseStatus::stable && r.figures.has_value(); }

// An unstable run without figures went non-finite: the fastest growth there is.
double growthOf(const CaseResult& r) { return r.figures ? r.figures->growth : std::numeric_limits<double>::infinity(); }

// Index of the worst case among those given, by the order the header states.
std::size_t worstOf(const std::vector<CaseResult>& results, const std::vector<std::size_t>& cases) {
    std::optional<std::size_t> fastestGrowth, firstFailed, leastAttenuation;
    for (const std::size_t i : cases) {
        const CaseResult& r = results[i];
        if (r.status == CaseStatus::unstable) {
            if (!fastestGrowth || growthOf(r) > growthOf(results[*fastestGrowth])) fastestGrowth = i;
        } else if (r.status == CaseStatus::failed) {
            if (!firstFailed) firstFailed = i;
        } else if (const auto a = attenuationDb(results, i);
                   a && (!leastAttenuation || *a < *attenuationDb(results, *leastAttenuation))) {
            leastAttenuation = i;
        }
    }
    return fastestGrowth.value_or(firstFailed.value_or(leastAttenuation.value_or(cases.front())));
}

}  // namespace

double quantile(const std::vector<double>& sorted, double p) {
    if (sorted.empty()) throw std::invalid_argument("quantile of no values");
    if (!(p >= 0.0 && p <= 1.0)) throw std::invalid_argument("quantile level must lie in [0, 1]");
    const double position = p * double(sorted.size() - 1);
    const auto below = static_cast<std::size_t>(std::floor(position));
    const std::size_t above = std::min(below + 1, sorted.size() - 1);
    return sorted[below] + (position - double(below)) * (sorted[above] - sorted[below]);
}

std::optional<double> attenuationDb(const CaseResult& open, const CaseResult& closed) {
    if (!isStable(closed) || !isStable(open)) return std::nullopt;
    return signal::attenuationDb(open.figures->residualVariance, closed.figures->residualVariance);
}

std::optional<double> attenuationDb(const std::vector<CaseResult>& results, std::size_t caseIndex) {
    return attenuationDb(results.at(openLoopCase(caseKey(caseIndex))), results.at(caseIndex));
}

std::vector<ControllerStatistics> controllerStatistics(const std::vector<CaseResult>& results) {
    if (results.empty() || results.size() % kCasesPerPlant != 0)
        throw std::invalid_argument("campaign results must hold whole plants, got " + std::to_string(results.size()) +
                                    " cases");
    for (std::size_t i = 0; i < results.size(); ++i)
        if (results[i].index != i) throw std::invalid_argument("campaign results are not one per case in order");
    const std::size_t plants = results.size() / kCasesPerPlant;
    std::vector<ControllerStatistics> all;
    for (std::size_t c = 0; c < kControllers.size(); ++c) {
        if (c == kOpenLoop) continue;
        for (std::size_t d = 0; d < kDisturbances.size(); ++d) {
            ControllerStatistics s{.controller = c, .disturbance = d, .plants = plants};
            std::vector<std::size_t> cases;
            std::vector<double> force;
            for (std::size_t p = 0; p < plants; ++p) {
                const std::size_t i = (p * kDisturbances.size() + d) * kControllers.size() + c;
                cases.push_back(i);
                const CaseResult& r = results[i];
                s.stable += r.status == CaseStatus::stable;
                s.unstable += r.status == CaseStatus::unstable;
                s.failed += r.status == CaseStatus::failed;
                if (const auto a = attenuationDb(results, i)) {
                    s.attenuationDb.push_back(*a);
                    force.push_back(r.figures->forceRms);
                }
            }
            std::sort(s.attenuationDb.begin(), s.attenuationDb.end());
            if (!s.attenuationDb.empty()) {
                s.attenuation = distribution(s.attenuationDb);
                s.forceRms = distribution(force);
            }
            s.worstCase = worstOf(results, cases);
            s.worstAttenuationDb = attenuationDb(results, s.worstCase);
            all.push_back(std::move(s));
        }
    }
    return all;
}

}  // namespace avcosim::campaign
