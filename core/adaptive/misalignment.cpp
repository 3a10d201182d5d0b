#include "core/adaptive/misalignment.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace avcosim::adaptive {

double misalignmentDb(std::span<const double> estimate, std::span<const double> truth) {
    double errorEnergy = 0.0, truthEnergy = 0.0;
    const std::size_t n = std::max(estimate.size(), truth.size());
    for (std::size_t k = 0; k < n; ++k) {
        const double h = k < truth.size() ? truth[k] : 0.0;
        const double hHat = k < estimate.size() ? estimate[k] : 0.0;
        errorEnergy += (hHat - h) * (hHat - h);
        truthEnergy += h * h;
    }
    if (!(truthEnergy > 0.0)) throw std::invalid_argument("misalignmentDb: the true response is all zero");
    return 10.0 * std::log10(errorEnergy / truthEnergy);
}

}  // namespace avcosim::adaptive
