// Minimising the peak over a frequency grid of a smooth function of some parameters (a scaled
// norm), as the scaling fits of D-K iteration do: the peak is replaced by a soft maximum
// tau log sum exp(s_k / tau), which has a gradient, and that is minimised by quasi-Newton steps.
#pragma once

#include <Eigen/Dense>

#include <functional>
#include <vector>

namespace avcosim::robust {

struct Objective {
    double value = 0.0;  // what is minimised
    Eigen::VectorXd gradient;
    double peak = 0.0;   // the true maximum of the values the soft maximum was taken of
};

// The soft maximum at temperature tau of values s_k with gradients g_k: value
// max + tau log sum exp((s_k - max) / tau), gradient sum of g_k weighted by the softmax weights.
Objective softMaximum(const std::vector<double>& values, const std::vector<Eigen::VectorXd>& gradients, double tau);

// BFGS with a backtracking line search (Armijo condition, up to 30 halvings) from x, at most
// `iterations` steps; stops early when no step decreases the objective or a step gains less
// than 1e-9.
Eigen::VectorXd minimizeByBfgs(const std::function<Objective(const Eigen::VectorXd&)>& objective, Eigen::VectorXd x,
                               int iterations);

}  // namespace avcosim::robust
