#include "master/studies/common/series_window.hpp"

#include "core/signal/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace avcosim::master {

std::span<const double> inWindow(std::span<const double> x, const Window& w, double sampleRate) {
    const auto first = std::size_t(std::ceil(w.from * sampleRate - 1e-9));
    const auto last = std::min(x.size(), std::size_t(std::ceil(w.to * sampleRate - 1e-9)));
    if (first >= last) throw std::invalid_argument("window holds no samples of the record");
    return x.subspan(first, last - first);
}

std::vector<double> valuesInTimeWindow(std::span<const double> time, std::span<const double> values, double from,
                                       double to) {
    std::vector<double> selected;
    for (std::size_t i = 0; i < time.size(); ++i)
        if (time[i] >= from && time[i] <= to) selected.push_back(values[i]);
    if (selected.empty())
        throw std::runtime_error("no sample in the window [" + std::to_string(from) + ", " + std::to_string(to) + "]");
    return selected;
}

double windowedRms(std::span<const double> time, std::span<const double> values, double from, double to) {
    return signal::rms(valuesInTimeWindow(time, values, from, to));
}

}  // namespace avcosim::master
