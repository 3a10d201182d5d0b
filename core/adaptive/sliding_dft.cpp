#include "core/adaptive/sliding_dft.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace avcosim::adaptive {

SlidingDft::SlidingDft(std::size_t length, double damping)
    : binCount_(length / 2 + 1), samples_(length), features_(length, 0.0) {
    if (!(damping > 0.0 && damping <= 1.0)) throw std::invalid_argument("SlidingDft: damping must be in (0, 1]");
    windowEndWeight_ = std::pow(damping, double(length));
    rotationRe_.resize(binCount_);
    rotationIm_.resize(binCount_);
    for (std::size_t k = 0; k < binCount_; ++k) {
        // Advancing the window by one sample multiplies X_k by exp(-2 pi i k / L) * r.
        const double angle = -2.0 * std::numbers::pi * double(k) / double(length);
        rotationRe_[k] = damping * std::cos(angle);
        rotationIm_[k] = damping * std::sin(angle);
    }
}

void SlidingDft::push(double x) {
    const std::size_t length = features_.size();
    // Before the push the oldest sample in the line is x(n-L).
    const double change = x - windowEndWeight_ * samples_.window()[length - 1];
    samples_.push(x);
    features_[0] = rotationRe_[0] * features_[0] + change;
    for (std::size_t k = 1; k < binCount_; ++k) {
        const std::size_t re = 2 * k - 1, im = 2 * k;
        if (im >= length) {  // the Nyquist bin of an even length, real
            features_[re] = rotationRe_[k] * features_[re] + change;
            continue;
        }
        const double a = features_[re], b = features_[im];
        features_[re] = rotationRe_[k] * a - rotationIm_[k] * b + change;
        features_[im] = rotationRe_[k] * b + rotationIm_[k] * a;
    }
}

double SlidingDft::binPower(std::size_t bin) const {
    const std::size_t re = bin == 0 ? 0 : 2 * bin - 1, im = 2 * bin;
    const double a = features_[re];
    return im < features_.size() && bin != 0 ? a * a + features_[im] * features_[im] : a * a;
}

void SlidingDft::reset() {
    samples_.clear();
    std::fill(features_.begin(), features_.end(), 0.0);
}

}  // namespace avcosim::adaptive
