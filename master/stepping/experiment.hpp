// The communication grid of a run: what the command line gives, completed by the defaults of
// the system or unit (DefaultExperiment).
#pragma once

#include "master/stepping/time_grid.hpp"

#include <optional>
#include <string>

namespace avcosim::master {

struct ExperimentSettings {
    std::optional<double> startTime, stopTime, stepSize;
};

// Each setting from 'requested' when present, else from 'defaults'; start time 0 when neither
// gives one. Throws std::invalid_argument naming 'defaultsSource' when no stop time or step
// size is known.
TimeGrid resolveGrid(const ExperimentSettings& requested, const ExperimentSettings& defaults,
                     const std::string& defaultsSource);

}  // namespace avcosim::master
