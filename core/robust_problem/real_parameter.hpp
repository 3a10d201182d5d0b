// Uncertain real parameters of the structure: a name, a nominal value, a range, and where in the
// structure the value goes.
#pragma once

#include "core/plant/structure.hpp"

#include <functional>
#include <string>
#include <vector>

namespace avcosim::robust_problem {

struct RealParameter {
    std::string name;
    double nominal = 0.0;
    double lower = 0.0, upper = 0.0;  // the range; nominal is its centre
    std::function<void(plant::Structure&, double)> apply;
};

// The study's two parameters (Annex A): k in [1.5, 2.5] for every spring, b in [0.008, 0.012] for
// every damper, nominal 2 and 0.01.
std::vector<RealParameter> studyParameters();

// Each spring's stiffness and each damper's damping on its own (k1..kn, b1..bn, same ranges):
// the structure the study ties to one k and one b.
std::vector<RealParameter> independentSpringParameters(const plant::Structure& structure);

}  // namespace avcosim::robust_problem
