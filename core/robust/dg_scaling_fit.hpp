// The D and G scalings of D-G-K mu-synthesis as rational functions of frequency. For a D-scaled
// matrix N normalised by a level beta, real diagonal G proves mixed mu of the unnormalised matrix
// below beta when
//   sigma_max((N - j G)(I + G^2)^(-1/2)) < 1
// (AB13MD's condition at level beta, with G D^-2 / beta written as G). AB13MD's own D and G jump
// between neighbouring frequencies, as they are far from unique, so no low-order fit follows them.
// Instead G is parametrised as g_i(w) = 2 Im h_i(j w) with h_i(s) = sum_p c_p p / (s + p) stable
// (and, when asked, log D adjusted by smooth bumps), and the parameters are chosen to minimise the
// peak of that scaled norm over the grid: scalings smooth by construction, and a G that the K-step
// realises exactly through Phi = h - h~ (Phi(j w) = j g(w); see g_scaling_transform.hpp).
#pragma once

#include "core/lti/state_space.hpp"

#include <vector>

namespace avcosim::robust {

// sigma_max((N - j G)(I + G^2)^(-1/2)) for G = diag(g).
double dgScaledNorm(const Eigen::MatrixXcd& N, const Eigen::VectorXd& g);

struct DgScaling {
    std::vector<lti::StateSpace> h;  // one per row of Delta (the real rows; empty systems elsewhere)
    Eigen::VectorXd poles;           // the p, shared by all rows
    // Below 1, these prove mixed mu of every N[k] below 1; above 1 they bound nothing (the test is
    // at level 1: N must be normalised by the level to be proven).
    double peakWithoutG = 0.0;       // max over the grid of sigma_max(N)
    double peak = 0.0;               // max over the grid of the scaled norm with the fitted G (and D)
    // Per frequency, the factor on each row's D that the fit chose (all 1 without D groups).
    std::vector<Eigen::VectorXd> dFactors;
};

// N[k]: the D-scaled, normalised matrix at frequencies[k]; realRows[i]: whether row i of Delta
// carries a real parameter (rows beyond realRows are complex). The poles are spread in log
// frequency over the band where sigma_max(N) is at least half its peak, widened by a decade on
// either side within the grid (increasing). Throws std::invalid_argument for mismatched sizes, an empty grid, non-square
// matrices smaller than realRows, or fewer than one pole.
// With dGroups (one group index per row of Delta; rows of one group share their D), the D is
// adjusted too, by log d = sum of Gaussians in log frequency at the poles, jointly with G.
DgScaling fitDgScaling(const std::vector<Eigen::MatrixXcd>& N, const std::vector<double>& frequencies,
                     const std::vector<bool>& realRows, int poles, const std::vector<int>& dGroups = {});

// g(w) = 2 Im h(j w) of a fitted h.
double gOf(const lti::StateSpace& h, double frequency);

}  // namespace avcosim::robust
