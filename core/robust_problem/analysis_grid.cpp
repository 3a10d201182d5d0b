#include "core/robust_problem/analysis_grid.hpp"

#include "core/lti/frequency_response.hpp"
#include "core/lti/stability.hpp"

#include <algorithm>
#include <cmath>

namespace avcosim::robust_problem {

namespace {

constexpr double kLightDamping = 0.3;
constexpr double kLowest = 1e-2, kHighest = 1e3;

}  // namespace

std::vector<double> analysisGrid(const lti::StateSpace& loop, int points) {
    std::vector<double> grid = lti::logspace(std::log10(kLowest), std::log10(kHighest), points);
    const Eigen::VectorXcd p = lti::poles(loop);
    for (Eigen::Index i = 0; i < p.size(); ++i) {
        const double wn = std::abs(p(i));
        if (p(i).imag() > 0.0 && -p(i).real() < kLightDamping * wn && wn > kLowest && wn < kHighest) {
            grid.push_back(wn);
            grid.push_back(p(i).imag());
        }
    }
    std::sort(grid.begin(), grid.end());
    grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
    return grid;
}

}  // namespace avcosim::robust_problem
