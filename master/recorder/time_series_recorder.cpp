#include "master/recorder/time_series_recorder.hpp"

#include <stdexcept>

namespace avcosim::master {

void TimeSeriesRecorder::runStarting(std::span<const std::string> columns, std::int64_t points) {
    const auto capacity = static_cast<std::size_t>(points > 0 ? points : 0);
    names_.assign(columns.begin(), columns.end());
    time_.clear();
    time_.reserve(capacity);
    columns_.assign(names_.size(), {});
    for (auto& column : columns_) column.reserve(capacity);
}

void TimeSeriesRecorder::pointObserved(double time, std::span<const double> values) {
    if (values.size() != columns_.size())
        throw std::logic_error("time series point of " + std::to_string(values.size()) + " values for " +
                               std::to_string(columns_.size()) + " columns");
    time_.push_back(time);
    for (std::size_t i = 0; i < values.size(); ++i) columns_[i].push_back(values[i]);
}

const std::vector<double>& TimeSeriesRecorder::column(const std::string& name) const {
    for (std::size_t i = 0; i < names_.size(); ++i)
        if (names_[i] == name) return columns_[i];
    std::string known;
    for (const auto& n : names_) known += (known.empty() ? "" : ", ") + n;
    throw std::runtime_error("the run recorded no variable '" + name + "' (recorded: " + known + ")");
}

}  // namespace avcosim::master
