// The two regressors of a filtered-reference controller: the recent reference samples x(n-k),
// which the control filter acts on, and the same reference passed through the secondary-path
// estimate, x'(n-k), along which the residual error changes when the weights change.
#pragma once

#include "core/adaptive/fir_filter.hpp"
#include "core/adaptive/tapped_delay_line.hpp"

#include <cstddef>
#include <span>
#include <vector>

namespace avcosim::adaptive {

class FilteredReference {
public:
    // Throws std::invalid_argument for length 0 or an empty / non-finite path estimate.
    FilteredReference(std::size_t length, std::vector<double> secondaryPathEstimate);

    void push(double reference) {
        reference_.push(reference);
        filtered_.push(secondaryPath_.filter(reference));
    }
    std::span<const double> reference() const { return reference_.window(); }
    std::span<const double> filtered() const { return filtered_.window(); }
    std::size_t length() const { return reference_.length(); }
    std::span<const double> secondaryPathTaps() const { return secondaryPath_.taps(); }
    void reset();

    // Delay lines, for saving and restoring the state exactly.
    TappedDelayLine& referenceLine() { return reference_; }
    TappedDelayLine& filteredLine() { return filtered_; }
    TappedDelayLine& secondaryPathLine() { return secondaryPath_.delayLine(); }
    const TappedDelayLine& referenceLine() const { return reference_; }
    const TappedDelayLine& filteredLine() const { return filtered_; }
    const TappedDelayLine& secondaryPathLine() const { return secondaryPath_.delayLine(); }

private:
    FirFilter secondaryPath_;
    TappedDelayLine reference_;
    TappedDelayLine filtered_;
};

}  // namespace avcosim::adaptive
