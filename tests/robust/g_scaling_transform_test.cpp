#include "core/robust/g_scaling_transform.hpp"

#include "core/lti/frequency_response.hpp"
#include "core/lti/stability.hpp"
#include "tests/robust/test_systems.hpp"

#include <gtest/gtest.h>

#include <complex>

namespace avcosim::robust {
namespace {

using Complex = std::complex<double>;

// h(s) = sum_p c_p p / (s + p) with the given poles and residues.
lti::StateSpace poleSum(const std::vector<double>& poles, const std::vector<double>& residues) {
    const Eigen::Index n = Eigen::Index(poles.size());
    lti::StateSpace h;
    h.A = Eigen::MatrixXd::Zero(n, n);
    h.B = Eigen::MatrixXd::Ones(n, 1);
    h.C.resize(1, n);
    for (Eigen::Index i = 0; i < n; ++i) {
        h.A(i, i) = -poles[std::size_t(i)];
        h.C(0, i) = residues[std::size_t(i)] * poles[std::size_t(i)];
    }
    h.D = Eigen::MatrixXd::Zero(1, 1);
    return h;
}

// Psi(jw)^H diag(1, -1) Psi(jw) = [[1, -j g], [j g, -1]] with g = 2 Im h(jw), and Psi, its
// inverse and the two-port are stable.
TEST(GScalingTransform, FactorsTheMultiplier) {
    const lti::StateSpace h = poleSum({0.1, 1.0, 10.0}, {0.8, -2.5, 1.7});
    const GScalingTransform t = gScalingTransform(h);
    EXPECT_TRUE(lti::isStable(t.psi));
    lti::StateSpace inverse = t.psi;
    inverse.A = t.psi.A - t.psi.B * t.psi.C;
    EXPECT_TRUE(lti::isStable(inverse));
    EXPECT_TRUE(lti::isStable(t.twoPort));
    const Eigen::Matrix2d J = Eigen::Vector2d(1.0, -1.0).asDiagonal();
    for (double w : lti::logspace(-3, 3, 25)) {
        const double g = 2.0 * lti::freqResponse(h, w)(0, 0).imag();
        Eigen::Matrix2cd Pi;
        Pi << 1.0, Complex(0.0, -g), Complex(0.0, g), -1.0;
        const Eigen::Matrix2cd psi = lti::freqResponse(t.psi, w);
        EXPECT_LT((psi.adjoint() * J * psi - Pi).norm(), 1e-8 * (1.0 + Pi.norm())) << "w = " << w;
    }
}

// Closing z = n w around the two-port gives v -> c = (Psi11 n + Psi12) / (Psi21 n + Psi22), of
// modulus below 1 exactly when |n|^2 - 2 g Im n - 1 < 0 (the D-G condition).
TEST(GScalingTransform, TwoPortMapsTheConditionToANorm) {
    const lti::StateSpace h = poleSum({0.3, 3.0}, {1.2, -0.6});
    const GScalingTransform t = gScalingTransform(h);
    std::mt19937 random(7);
    for (double w : {0.05, 0.4, 2.0, 20.0}) {
        const Eigen::Matrix2cd T = lti::freqResponse(t.twoPort, w);
        const double g = 2.0 * lti::freqResponse(h, w)(0, 0).imag();
        for (int trial = 0; trial < 20; ++trial) {
            const Complex n = 1.5 * testing::randomComplex(1, random)(0, 0);
            // c = T11 v + T12 z, w = T21 v + T22 z, z = n w.
            const Complex closed = T(0, 0) + T(0, 1) * n * T(1, 0) / (1.0 - n * T(1, 1));
            const double condition = std::norm(n) - 2.0 * g * n.imag() - 1.0;
            EXPECT_EQ(std::abs(closed) < 1.0, condition < 0.0) << "w " << w << " n " << n;
        }
    }
}

TEST(GScalingTransform, RefusesBadInput) {
    lti::StateSpace proper = poleSum({1.0}, {1.0});
    proper.D(0, 0) = 0.5;
    EXPECT_THROW(gScalingTransform(proper), std::invalid_argument);
    EXPECT_THROW(gScalingTransform(poleSum({-1.0}, {1.0})), std::invalid_argument);
}

}  // namespace
}  // namespace avcosim::robust
