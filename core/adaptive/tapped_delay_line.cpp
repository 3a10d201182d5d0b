#include "core/adaptive/tapped_delay_line.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace avcosim::adaptive {

TappedDelayLine::TappedDelayLine(std::size_t length) : length_(length), samples_(2 * length, 0.0) {
    if (length == 0) throw std::invalid_argument("TappedDelayLine: length must be at least 1");
}

void TappedDelayLine::clear() {
    std::fill(samples_.begin(), samples_.end(), 0.0);
    head_ = 0;
}

void TappedDelayLine::restore(std::span<const double> storage, std::size_t head) {
    if (storage.size() != samples_.size() || head >= length_)
        throw std::invalid_argument("TappedDelayLine::restore: saved line has storage " +
                                    std::to_string(storage.size()) + " and head " +
                                    std::to_string(head) + ", this line needs storage " +
                                    std::to_string(samples_.size()) + " and head < " +
                                    std::to_string(length_));
    std::copy(storage.begin(), storage.end(), samples_.begin());
    head_ = head;
}

}  // namespace avcosim::adaptive
