#include "core/adaptive/path_contribution.hpp"

#include "core/adaptive/fir_filter.hpp"
#include "core/adaptive/vector_ops.hpp"

#include <algorithm>

namespace avcosim::adaptive {

PathContribution::PathContribution(std::vector<double> pathTaps, const char* what)
    : taps_(checkedTaps(std::move(pathTaps), what)), controls_(std::max<std::size_t>(taps_.size() - 1, 1)) {}

double PathContribution::predicted() const {
    return dot(std::span<const double>(taps_).subspan(1), controls_.window());
}

}  // namespace avcosim::adaptive
