#include "core/adaptive/fir_filter.hpp"

#include "core/adaptive/vector_ops.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace avcosim::adaptive {

void requireFiniteTaps(std::span<const double> taps, const char* what) {
    if (taps.empty()) throw std::invalid_argument(std::string(what) + ": no taps");
    for (std::size_t k = 0; k < taps.size(); ++k)
        if (!std::isfinite(taps[k]))
            throw std::invalid_argument(std::string(what) + ": tap " + std::to_string(k) +
                                        " is not finite");
}

std::vector<double> checkedTaps(std::vector<double> taps, const char* what) {
    requireFiniteTaps(taps, what);
    return taps;
}

FirFilter::FirFilter(std::vector<double> taps, const char* what)
    : taps_(checkedTaps(std::move(taps), what)), line_(taps_.size()) {}

double FirFilter::filter(double x) {
    line_.push(x);
    return dot(taps_, line_.window());
}

}  // namespace avcosim::adaptive
