#include "core/robust/mu_peak.hpp"

#include "core/robust/frequency_response.hpp"
#include "core/robust/mu_lower_bound.hpp"
#include "core/robust/mu_upper_bound.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace avcosim::robust {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Golden-section maximisation of f(exp(u)) over u in [log lo, log hi], to a bracket of
// log(1 + tolerance); f is called at every point tried (it keeps the best itself).
void goldenSection(double lo, double hi, double tolerance, const std::function<double(double)>& f) {
    const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
    double a = std::log(lo), b = std::log(hi);
    double c = b - ratio * (b - a), d = a + ratio * (b - a);
    double fc = f(std::exp(c)), fd = f(std::exp(d));
    while (b - a > std::log1p(tolerance)) {
        if (fc >= fd) {
            b = d;
            d = c;
            fd = fc;
            c = b - ratio * (b - a);
            fc = f(std::exp(c));
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + ratio * (b - a);
            fd = f(std::exp(d));
        }
    }
}

// The bracket of grid point i (at a positive frequency): its neighbours, or a decade beyond the
// grid's ends (and beyond a neighbour at omega = 0, which the limits cover).
std::pair<double, double> bracket(const std::vector<MuAtFrequency>& points, std::size_t i) {
    const double w = points[i].frequency;
    const double lo = i > 0 && points[i - 1].frequency > 0.0 ? points[i - 1].frequency : w / 10.0;
    const double hi = i + 1 < points.size() ? points[i + 1].frequency : w * 10.0;
    return {lo, hi};
}

// Indices of the grid's local maxima of value(point), largest first, at most count.
std::vector<std::size_t> largestLocalMaxima(const std::vector<MuAtFrequency>& points,
                                            const std::function<double(const MuAtFrequency&)>& value, int count) {
    std::vector<std::size_t> maxima;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const double v = value(points[i]);
        const bool positive = points[i].frequency > 0.0 && std::isfinite(points[i].frequency);
        if (positive && (i == 0 || v >= value(points[i - 1])) && (i + 1 == points.size() || v >= value(points[i + 1])))
            maxima.push_back(i);
    }
    std::sort(maxima.begin(), maxima.end(),
              [&](std::size_t a, std::size_t b) { return value(points[a]) > value(points[b]); });
    if (maxima.size() > static_cast<std::size_t>(count)) maxima.resize(static_cast<std::size_t>(count));
    return maxima;
}

}  // namespace

MuPeak muPeak(const lti::StateSpace& M, const BlockStructure& blocks, const MuAnalysis& grid,
              const MuPeakOptions& options) {
    const auto& points = grid.points;
    if (points.empty()) throw std::invalid_argument("muPeak: the grid analysis holds no frequency");
    const FrequencyResponse response(M);
    MuPeak peak{.upper = grid.peakUpper, .upperFrequency = grid.peakUpperFrequency, .lower = grid.peakLower,
                .lowerFrequency = grid.peakLowerFrequency, .frequencyTolerance = options.frequencyTolerance};
    for (const MuAtFrequency& p : points)
        if (p.frequency == grid.peakLowerFrequency && p.lower == grid.peakLower) peak.perturbation = p.perturbation;

    const auto upperAt = [&](double omega) {
        ++peak.evaluations;
        const double bound = muUpperBound(response.at(omega), blocks).bound;
        if (bound > peak.upper) {
            peak.upper = bound;
            peak.upperFrequency = omega;
        }
        return bound;
    };
    const auto lowerAt = [&](double omega) {
        ++peak.evaluations;
        MuLowerBound lower = muLowerBound(response.at(omega), blocks);
        if (lower.bound > peak.lower) {
            peak.lower = lower.bound;
            peak.lowerFrequency = omega;
            peak.perturbation = std::move(lower.perturbation);
        }
        return lower.bound;
    };

    // The limits below and above the grid.
    upperAt(0.0);
    upperAt(kInfinity);
    for (const std::size_t i : largestLocalMaxima(points, [](const MuAtFrequency& p) { return p.upper; },
                                                  options.localMaxima)) {
        const auto [lo, hi] = bracket(points, i);
        goldenSection(lo, hi, options.frequencyTolerance, upperAt);
    }

    const bool withLower = std::any_of(points.begin(), points.end(), [](const auto& p) { return p.lower > 0.0; });
    if (!withLower) return peak;
    lowerAt(0.0);
    lowerAt(kInfinity);
    // Around the upper bound's peak (a bracket of the grid's spacing there) and the lower's own.
    if (std::isfinite(peak.upperFrequency) && peak.upperFrequency > 0.0) {
        const auto nearest = std::min_element(points.begin(), points.end(), [&](const auto& a, const auto& b) {
            return std::abs(std::log(a.frequency / peak.upperFrequency)) <
                   std::abs(std::log(b.frequency / peak.upperFrequency));
        });
        const auto [lo, hi] = bracket(points, static_cast<std::size_t>(nearest - points.begin()));
        goldenSection(std::min(lo, peak.upperFrequency), std::max(hi, peak.upperFrequency), options.frequencyTolerance,
                      lowerAt);
    }
    for (const std::size_t i : largestLocalMaxima(points, [](const MuAtFrequency& p) { return p.lower; }, 1)) {
        const auto [lo, hi] = bracket(points, i);
        goldenSection(lo, hi, options.frequencyTolerance, lowerAt);
    }
    return peak;
}

}  // namespace avcosim::robust
