#include "core/robust/magnitude_fit.hpp"
#include "core/robust/frequency_response.hpp"
#include "core/lti/frequency_response.hpp"
#include "core/lti/stability.hpp"
#include "core/lti/transfer_function.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace avcosim::robust {
namespace {

std::vector<double> magnitudesOf(const lti::StateSpace& d, const std::vector<double>& grid) {
    const FrequencyResponse r(d);
    std::vector<double> m;
    for (const double w : grid) m.push_back(std::abs(r.at(w)(0, 0)));
    return m;
}

// Zeros of a biproper SISO system: eigenvalues of A - B D^-1 C.
Eigen::VectorXcd zeros(const lti::StateSpace& d) {
    return Eigen::EigenSolver<Eigen::MatrixXd>(d.A - d.B * d.C / d.D(0, 0)).eigenvalues();
}

TEST(MagnitudeFit, ReproducesRepresentableMagnitudes) {
    const auto grid = lti::logspace(-2, 2, 60);
    const lti::StateSpace first = lti::tf({0.5, 1.0}, {1.0, 20.0});                       // 0.5 (s + 2)/(s + 20)
    const lti::StateSpace second = lti::tf({3.0, 1.2, 12.0}, {1.0, 2.0, 1.0});            // lightly damped zeros
    for (const auto& [d, order] : {std::pair{first, 1}, std::pair{second, 2}}) {
        const MagnitudeFit fit = fitMagnitude(grid, magnitudesOf(d, grid), order);
        EXPECT_LT(fit.maxLog10Error, 1e-6) << "order " << order;
        EXPECT_EQ(fit.system.states(), order);
        EXPECT_TRUE(lti::isStable(fit.system));
        EXPECT_LT(zeros(fit.system).real().maxCoeff(), 0.0);
    }
}

TEST(MagnitudeFit, OrderGrowsUntilTheToleranceIsMet) {
    const auto grid = lti::logspace(-2, 2, 50);
    const lti::StateSpace d = lti::tf({1.0, 3.0, 2.0}, {1.0, 30.0, 200.0});  // (s+1)(s+2)/((s+10)(s+20))
    const auto m = magnitudesOf(d, grid);
    const MagnitudeFit constant = fitMagnitude(grid, m, 0);
    EXPECT_GT(constant.maxLog10Error, 0.5);
    const MagnitudeFit fit = fitMagnitudeUpToOrder(grid, m, 4, 1e-3);
    EXPECT_LE(fit.maxLog10Error, 1e-3);
    EXPECT_LE(fit.order, 2);
    EXPECT_GE(fit.order, 1);
    // A non-rational curve: the best order is returned with its honest error.
    std::vector<double> ramp;
    for (const double w : grid) ramp.push_back(1.0 + std::sqrt(w));
    const MagnitudeFit rough = fitMagnitudeUpToOrder(grid, ramp, 3, 1e-9);
    EXPECT_GT(rough.maxLog10Error, 1e-9);
    EXPECT_LT(rough.maxLog10Error, 0.05);
}

// A step in magnitude that order 1 cannot follow everywhere: weighted on the low band only, the fit
// follows that band closely and leaves the error to the unweighted band.
TEST(MagnitudeFit, WeightsDecideWhereTheErrorGoes) {
    const auto grid = lti::logspace(-2, 2, 81);
    std::vector<double> m, lowBand;
    for (const double w : grid) {
        m.push_back(w < 1.0 ? 1.0 + w : 10.0 / (1.0 + 1.0 / w));
        lowBand.push_back(w < 1.0 ? 1.0 : 0.0);
    }
    const MagnitudeFit weighted = fitMagnitude(grid, m, 1, lowBand);
    const FrequencyResponse r(weighted.system);
    double lowError = 0.0, highError = 0.0;
    for (std::size_t k = 0; k < grid.size(); ++k) {
        const double e = std::abs(std::log10(std::abs(r.at(grid[k])(0, 0)) / m[k]));
        double& band = grid[k] < 1.0 ? lowError : highError;
        band = std::max(band, e);
    }
    EXPECT_NEAR(weighted.maxLog10Error, lowError, 1e-12) << "the reported error is the weighted one";
    EXPECT_LT(lowError, 0.02);
    EXPECT_GT(highError, 5.0 * lowError);
    EXPECT_LT(lowError, fitMagnitude(grid, m, 1).maxLog10Error);
}

TEST(MagnitudeFit, BadDataIsRefused) {
    EXPECT_THROW(fitMagnitude({}, {}, 1), std::invalid_argument);
    EXPECT_THROW(fitMagnitude({1.0, 2.0}, {1.0}, 1), std::invalid_argument);
    EXPECT_THROW(fitMagnitude({1.0, 2.0}, {1.0, 0.0}, 1), std::invalid_argument);
    EXPECT_THROW(fitMagnitude({1.0, NAN}, {1.0, 1.0}, 1), std::invalid_argument);
    EXPECT_THROW(fitMagnitude({1.0, 2.0}, {1.0, 1.0}, -1), std::invalid_argument);
    EXPECT_THROW(fitMagnitude({1.0, 2.0}, {1.0, 1.0}, 1, {1.0}), std::invalid_argument);
    EXPECT_THROW(fitMagnitude({1.0, 2.0}, {1.0, 1.0}, 1, {1.0, -1.0}), std::invalid_argument);
    EXPECT_THROW(fitMagnitude({1.0, 2.0}, {1.0, 1.0}, 1, {0.0, 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace avcosim::robust
