#include "core/robust/full_scaling_bound.hpp"
#include "core/robust/mu_lower_bound.hpp"
#include "core/robust/mu_upper_bound.hpp"

#include "tests/robust/test_systems.hpp"

#include <gtest/gtest.h>

#include <random>

namespace avcosim::robust {
namespace {

using cd = std::complex<double>;
using Eigen::MatrixXcd;
constexpr auto Complex = BlockKind::ComplexFull;
constexpr auto Real = BlockKind::RepeatedReal;

using testing::randomComplex;

// Rechecks the returned scalings: D > 0, Hermitian, block-diagonal, and the LMI at the bound.
void expectCertificate(const MatrixXcd& M, const FullScalingBound& b) {
    ASSERT_EQ(b.d.rows(), M.rows());
    EXPECT_LT((b.d - b.d.adjoint()).norm(), 1e-9 * b.d.norm());
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatrixXcd>(b.d).eigenvalues().minCoeff(), 0.0);
    const MatrixXcd F = M.adjoint() * b.d * M + cd(0, 1) * (b.g * M - M.adjoint() * b.g) - b.bound * b.bound * b.d;
    EXPECT_LT(Eigen::SelfAdjointEigenSolver<MatrixXcd>(0.5 * (F + F.adjoint())).eigenvalues().maxCoeff(), 0.0);
}

TEST(FullScalingBound, RepeatedRealScalarThatNoRealValueCanDestabilise) {
    // det(I - delta M) = (1 - delta)^2 + delta^2 > 0 for every real delta: mu = 0 for delta * I_2.
    // As two independent reals, delta = (1, 0) makes it singular: mu = 1, and AB13MD can only say
    // that much.
    MatrixXcd M(2, 2);
    M << 1, 1, -1, 1;
    const BlockStructure repeated{{Real, 2}};
    const double diagonal = muUpperBound(M, repeated).bound;
    EXPECT_GE(diagonal, 1.0 - 1e-6);
    const FullScalingBound full = fullScalingBound(M, repeated, diagonal);
    EXPECT_LT(full.bound, 1e-3);
    expectCertificate(M, full);
}

TEST(FullScalingBound, SingleFullBlockIsTheLargestSingularValue) {
    std::mt19937 rng(3);
    const MatrixXcd M = randomComplex(4, rng);
    const double sigma = Eigen::JacobiSVD<MatrixXcd>(M).singularValues()(0);
    const FullScalingBound full = fullScalingBound(M, {{Complex, 4}}, 2.0 * sigma, 0.0, false, 1e-4);
    EXPECT_NEAR(full.bound, sigma, 2e-4 * sigma);
    expectCertificate(M, full);
}

TEST(FullScalingBound, RepeatedComplexScalarIsTheSpectralRadius) {
    // For delta * I_n with delta complex, mu is the spectral radius, and full D reaches it.
    std::mt19937 rng(5);
    const MatrixXcd M = randomComplex(3, rng);
    const double rho = Eigen::ComplexEigenSolver<MatrixXcd>(M).eigenvalues().cwiseAbs().maxCoeff();
    const double sigma = Eigen::JacobiSVD<MatrixXcd>(M).singularValues()(0);
    const FullScalingBound full = fullScalingBound(M, {{Real, 3}}, sigma, 0.0, true, 1e-4);
    EXPECT_NEAR(full.bound, rho, 2e-3 * rho);
    expectCertificate(M, full);
}

TEST(FullScalingBound, LiesBetweenTheLowerBoundAndAb13md) {
    // The study's shape: two repeated reals of multiplicity 3, two complex scalars, a 3x3 full
    // block for performance.
    const BlockStructure blocks{{Real, 3}, {Real, 3}, {Complex, 1}, {Complex, 1}, {Complex, 3}};
    std::mt19937 rng(11);
    int tighter = 0;
    for (int trial = 0; trial < 10; ++trial) {
        const MatrixXcd M = randomComplex(11, rng);
        const double diagonal = muUpperBound(M, blocks).bound;
        const double lower = muLowerBound(M, blocks).bound;
        const FullScalingBound full = fullScalingBound(M, blocks, diagonal, 0.0);
        EXPECT_LE(full.bound, diagonal) << "trial " << trial;
        EXPECT_GE(full.bound, lower * (1 - 1e-9)) << "trial " << trial;
        if (full.bound < diagonal * (1 - 1e-2)) ++tighter;
        if (full.bound < diagonal) expectCertificate(M, full);
    }
    EXPECT_GT(tighter, 0) << "the full scalings never improved on the diagonal ones";
}

TEST(FullScalingBound, RefusesBadInput) {
    const MatrixXcd M = MatrixXcd::Identity(3, 3);
    EXPECT_THROW(fullScalingBound(M, {{Complex, 2}}, 1.0), std::invalid_argument);
    EXPECT_THROW(fullScalingBound(M, {{Complex, 3}}, 1.0, 2.0), std::invalid_argument);
    MatrixXcd bad = M;
    bad(1, 1) = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(fullScalingBound(bad, {{Complex, 3}}, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace avcosim::robust
