#include "fmu_plant/three_cart_plant/input_delay.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace avcosim::plant {

InputDelay::InputDelay(double delay, std::size_t capacity) : delay_(delay) {
    if (!std::isfinite(delay) || delay < 0.0)
        throw std::invalid_argument("input delay must be finite and >= 0 s, got " + std::to_string(delay));
    if (delay > 0.0) {
        if (capacity == 0) throw std::invalid_argument("an input delay needs a buffer of at least one sample");
        ring_.resize(capacity + 1);  // + 1: the sample of the current step
    }
}

// Keeps the newest sample at or before `time` (still needed) and drops everything before it.
void InputDelay::dropOlderThan(double time) {
    while (count_ >= 2 && at(1).time <= time) {
        oldest_ = (oldest_ + 1) % ring_.size();
        --count_;
    }
}

double InputDelay::apply(double t, double u) {
    if (delay_ == 0.0) return u;
    const double due = t - delay_ + 1e-9 * (1.0 + std::abs(t));
    dropOlderThan(due);
    if (count_ == ring_.size())
        throw std::length_error("input delay of " + std::to_string(delay_) + " s spans more than " +
                                std::to_string(ring_.size() - 1) + " steps: raise delayBufferLength or lengthen the step");
    ring_[(oldest_ + count_) % ring_.size()] = Sample{t, u};
    ++count_;
    dropOlderThan(due);
    return at(0).time <= due ? at(0).value : 0.0;
}

std::vector<double> InputDelay::samples() const {
    std::vector<double> pairs;
    for (std::size_t i = 0; i < count_; ++i) {
        pairs.push_back(at(i).time);
        pairs.push_back(at(i).value);
    }
    return pairs;
}

void InputDelay::restore(const std::vector<double>& timeValuePairs) {
    if (timeValuePairs.size() % 2 != 0 || timeValuePairs.size() / 2 > ring_.size())
        throw std::invalid_argument("input delay state does not fit this buffer");
    oldest_ = 0;
    count_ = timeValuePairs.size() / 2;
    for (std::size_t i = 0; i < count_; ++i) ring_[i] = Sample{timeValuePairs[2 * i], timeValuePairs[2 * i + 1]};
}

}  // namespace avcosim::plant
