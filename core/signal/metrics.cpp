#include "core/signal/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace avcosim::signal {

namespace {
void requireSamples(std::span<const double> x, const char* what) {
    if (x.empty()) throw std::invalid_argument(std::string(what) + " of an empty sequence");
}
}  // namespace

double mean(std::span<const double> x) {
    requireSamples(x, "mean");
    double sum = 0.0;
    for (double v : x) sum += v;
    return sum / static_cast<double>(x.size());
}

double variance(std::span<const double> x) {
    requireSamples(x, "variance");
    // Two passes: subtracting the mean first avoids the cancellation of E[x^2] - E[x]^2.
    const double m = mean(x);
    double sum = 0.0;
    for (double v : x) sum += (v - m) * (v - m);
    return sum / static_cast<double>(x.size());
}

double rms(std::span<const double> x) {
    requireSamples(x, "rms");
    double sum = 0.0;
    for (double v : x) sum += v * v;
    return std::sqrt(sum / static_cast<double>(x.size()));
}

std::vector<double> movingRms(std::span<const double> x, std::size_t window) {
    if (window == 0 || window > x.size())
        throw std::invalid_argument("moving rms: window of " + std::to_string(window) + " samples for a sequence of " +
                                    std::to_string(x.size()));
    std::vector<double> result;
    result.reserve(x.size() - window + 1);
    // Running sum in long double: adding and removing squares over millions of samples would
    // otherwise leave a visible drift in quiet stretches.
    long double sum = 0.0L;
    for (std::size_t i = 0; i < window; ++i) sum += static_cast<long double>(x[i]) * x[i];
    result.push_back(std::sqrt(static_cast<double>(std::max(sum, 0.0L)) / static_cast<double>(window)));
    for (std::size_t i = window; i < x.size(); ++i) {
        sum += static_cast<long double>(x[i]) * x[i] - static_cast<long double>(x[i - window]) * x[i - window];
        result.push_back(std::sqrt(static_cast<double>(std::max(sum, 0.0L)) / static_cast<double>(window)));
    }
    return result;
}

double attenuationDb(double referenceVariance, double controlledVariance) {
    auto valid = [](double v) { return std::isfinite(v) && v > 0.0; };
    if (!valid(referenceVariance) || !valid(controlledVariance))
        throw std::invalid_argument("attenuation needs two finite positive variances, got " +
                                    std::to_string(referenceVariance) + " and " + std::to_string(controlledVariance));
    return 10.0 * std::log10(referenceVariance / controlledVariance);
}

}  // namespace avcosim::signal
