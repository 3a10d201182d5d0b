// Sliding discrete Fourier transform of the last L samples of a signal, updated in O(L) per
// sample: X_k(n) = sum_{m<L} r^m x(n-m) exp(-2 pi i k m / L), for the bins k = 0 .. L/2 a real
// signal needs. The recursion X_k(n) = r W_k X_k(n-1) + x(n) - r^L x(n-L) sits on the unit
// circle for r = 1, so rounding errors random-walk instead of dying out; they stay near 1e-13 of
// |X_k| after 10^6 samples (tested), far below what matters. A damping r < 1 forgets them but
// weighs the window by r^m, which leaks a tone sitting on a bin into its neighbours (r = 0.99999
// with L = 640 already cost the adaptive study about 15 dB), so r = 1 is the filters' default.
//
// features() lists the transform as L real numbers: X_0, then Re X_k, Im X_k for 0 < k < L/2,
// then X_{L/2} when L is even. A filter on these features spans the same space as an L-tap FIR.
#pragma once

#include "core/adaptive/tapped_delay_line.hpp"

#include <cstddef>
#include <span>
#include <vector>

namespace avcosim::adaptive {

class SlidingDft {
public:
    // Throws std::invalid_argument for length 0 or a damping outside (0, 1].
    SlidingDft(std::size_t length, double damping);

    void push(double x);
    std::span<const double> features() const { return features_; }
    std::size_t length() const { return features_.size(); }
    std::size_t binCount() const { return binCount_; }
    // The bin a feature belongs to (0 .. binCount() - 1).
    std::size_t binOf(std::size_t feature) const { return (feature + 1) / 2; }
    // |X_k|^2 of bin k.
    double binPower(std::size_t bin) const;
    void reset();

    // Everything pushed so far is in the delay line and the features, for saving and restoring.
    TappedDelayLine& samples() { return samples_; }
    const TappedDelayLine& samples() const { return samples_; }
    std::span<double> mutableFeatures() { return features_; }

private:
    std::size_t binCount_;
    double windowEndWeight_;                  // r^L
    std::vector<double> rotationRe_, rotationIm_;  // r W_k per bin
    TappedDelayLine samples_;
    std::vector<double> features_;
};

}  // namespace avcosim::adaptive
