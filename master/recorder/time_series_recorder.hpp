// An observer that keeps every recorded value of a run in memory, by column, for the code that
// scores the run: the values are the doubles the units returned, bit for bit. Storage for the
// whole grid is reserved when the run starts, so that recording a point allocates nothing.
#pragma once

#include "master/stepping/observer.hpp"

#include <string>
#include <vector>

namespace avcosim::master {

class TimeSeriesRecorder final : public Observer {
public:
    void runStarting(std::span<const std::string> columns, std::int64_t points) override;
    void pointObserved(double time, std::span<const double> values) override;
    void runEnded() override {}

    // The communication points recorded so far (all of them after a run that succeeded).
    std::size_t rows() const { return time_.size(); }
    const std::vector<double>& time() const { return time_; }
    const std::vector<std::string>& names() const { return names_; }
    // Throws std::runtime_error listing the recorded columns when the name is not one of them.
    const std::vector<double>& column(const std::string& name) const;

private:
    std::vector<std::string> names_;
    std::vector<double> time_;
    std::vector<std::vector<double>> columns_;
};

}  // namespace avcosim::master
