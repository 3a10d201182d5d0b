#include "master/stepping/experiment.hpp"

#include <stdexcept>

namespace avcosim::master {

TimeGrid resolveGrid(const ExperimentSettings& requested, const ExperimentSettings& defaults,
                     const std::string& defaultsSource) {
    const double start = requested.startTime.value_or(defaults.startTime.value_or(0.0));
    const auto stop = requested.stopTime ? requested.stopTime : defaults.stopTime;
    const auto step = requested.stepSize ? requested.stepSize : defaults.stepSize;
    if (!stop)
        throw std::invalid_argument("no stop time: give --stop-time (" + defaultsSource +
                                    " has no DefaultExperiment stopTime)");
    if (!step)
        throw std::invalid_argument("no step size: give --step (" + defaultsSource +
                                    " has no DefaultExperiment stepSize)");
    return TimeGrid(start, *stop, *step);
}

}  // namespace avcosim::master
