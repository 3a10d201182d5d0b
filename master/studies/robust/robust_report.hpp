// The robust study's text and plots: the design problem, the designs beside the study's figures,
// the two upper bounds of mu, the designs on the plant unit's model, the co-simulation, and the
// plots of mu, the Bode magnitudes, the reduction curves and the time histories.
#pragma once

#include "core/lti/state_space.hpp"
#include "core/plant/structure.hpp"
#include "core/robust/uncertain_system.hpp"
#include "core/robust_problem/robust_designs.hpp"
#include "master/studies/common/study_report.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace avcosim::master {

// P: the nominal generalized plant; tied: the uncertain one; designFolder: where the record was read.
void describeProblem(StudyReport& report, const lti::StateSpace& P, const robust::UncertainSystem& tied,
                     const std::vector<double>& grid, const std::filesystem::path& designFolder);

// The designs beside the study's (ch. 4) and on the plant unit's model, from the metrics sections.
void compareWithStudy(StudyReport& report, const nlohmann::ordered_json& metrics,
                      const robust_problem::RobustDesigns& designs);

// The co-simulated loop and the worst cases realised as plants (one note per controller).
void describeCosimulation(StudyReport& report, const std::vector<std::string>& realisationNotes);

// Bode magnitudes, reduction curves, mu over frequency and the time histories of x2 and fs; runs
// in divergedRuns (CSV names) are left out of the time plots.
void addRobustPlots(StudyReport& report, const plant::Structure& structure,
                    const robust_problem::RobustDesigns& designs, const std::filesystem::path& folder,
                    const std::set<std::string>& divergedRuns);

}  // namespace avcosim::master
