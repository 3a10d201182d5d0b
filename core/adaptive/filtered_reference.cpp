#include "core/adaptive/filtered_reference.hpp"

namespace avcosim::adaptive {

FilteredReference::FilteredReference(std::size_t length, std::vector<double> secondaryPathEstimate)
    : secondaryPath_(std::move(secondaryPathEstimate), "secondary-path estimate"), reference_(length), filtered_(length) {}

void FilteredReference::reset() {
    secondaryPath_.reset();
    reference_.clear();
    filtered_.clear();
}

}  // namespace avcosim::adaptive
