// The robust study's figures by design, as metrics.json sections: how the build made the designs
// (the record avcosim-robust-design wrote) and, for each controller, its robustness analysis, its
// worst case realised as a plant and its co-simulated RMS figures.
#pragma once

#include "master/studies/robust/controller_robustness.hpp"
#include "master/studies/robust/plant_realisation.hpp"
#include "master/studies/robust/robust_cosimulation.hpp"
#include "core/robust_problem/robust_designs.hpp"

#include <nlohmann/json.hpp>

#include <vector>

namespace avcosim::master {

// hinf, hinf_shared_noise (the design with one input feeding both noise weights, made here),
// each DK run and each reduction by its controller key, and frequency_grid.
nlohmann::ordered_json designMetrics(const robust_problem::RobustDesigns& designs, const plant::Structure& structure,
                                     const std::vector<double>& grid);

// What one controller's analysis and co-simulations gave.
struct ControllerFindings {
    ControllerRobustness robustness;
    WorstCaseRealisation worst;
    double physicalAbscissa = 0.0;  // of its loop with the plant unit's model
    std::string unit;               // the controller unit it ran as
    LoopRms nominal, worstCase;     // co-simulated on the nominal and the worst-case plant
};

// Adds the controller's figures to m (its section, which may hold DK or reduction fields already).
void addControllerMetrics(nlohmann::ordered_json& m, const robust_problem::StudyController& c,
                          const robust_problem::RobustDesigns& designs, const ControllerFindings& f);

}  // namespace avcosim::master
