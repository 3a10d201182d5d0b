// Circular delay line of the most recent samples of a signal, read newest first as one
// contiguous window so that FIR outputs and weight updates are single dot products.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace avcosim::adaptive {

class TappedDelayLine {
public:
    // Throws std::invalid_argument for length 0.
    explicit TappedDelayLine(std::size_t length);

    // Shifts the line by one sample: x becomes window()[0], the oldest sample drops out.
    void push(double x) {
        head_ = (head_ == 0 ? length_ : head_) - 1;
        // Each sample is stored twice, length_ apart, so the window never wraps around.
        samples_[head_] = x;
        samples_[head_ + length_] = x;
    }
    // window()[k] is the sample pushed k pushes ago (zero before anything was pushed).
    std::span<const double> window() const { return {samples_.data() + head_, length_}; }
    std::size_t length() const { return length_; }
    void clear();

    // Raw storage and position, for saving and restoring the line exactly.
    std::span<const double> storage() const { return samples_; }
    std::size_t head() const { return head_; }
    // Throws std::invalid_argument if the storage size or head does not fit this line.
    void restore(std::span<const double> storage, std::size_t head);

private:
    std::size_t length_;
    std::size_t head_ = 0;
    std::vector<double> samples_;
};

}  // namespace avcosim::adaptive
