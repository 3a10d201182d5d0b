#include "core/robust/frequency_response.hpp"
#include "core/robust/mu_lower_bound.hpp"
#include "core/robust/mu_upper_bound.hpp"

#include "tests/robust/test_systems.hpp"

#include <gtest/gtest.h>

#include <random>

namespace avcosim::robust {
namespace {

using cd = std::complex<double>;
constexpr auto Complex = BlockKind::ComplexFull;
constexpr auto Real = BlockKind::RepeatedReal;

using testing::randomComplex;

// The lower bound's perturbation must be structured, of size 1/bound, and make I - M Delta singular.
void expectCertificate(const Eigen::MatrixXcd& M, const BlockStructure& blocks, const MuLowerBound& lower) {
    ASSERT_GT(lower.bound, 0.0);
    const auto& delta = lower.perturbation;
    EXPECT_NEAR(perturbationSize(delta, blocks) * lower.bound, 1.0, 1e-9);
    const auto offsets = blockOffsets(blocks);
    for (std::size_t i = 0; i < blocks.size(); ++i) {
        const auto block = delta.block(offsets[i], offsets[i], blocks[i].size, blocks[i].size);
        if (blocks[i].kind == Real) {
            EXPECT_NEAR(block.imag().cwiseAbs().maxCoeff(), 0.0, 1e-12);
            const Eigen::MatrixXcd scalarI = block(0, 0) * Eigen::MatrixXcd::Identity(blocks[i].size, blocks[i].size);
            EXPECT_NEAR((block - scalarI).cwiseAbs().maxCoeff(), 0.0, 1e-12);
        }
    }
    Eigen::MatrixXcd offDiagonal = delta;
    for (std::size_t i = 0; i < blocks.size(); ++i)
        offDiagonal.block(offsets[i], offsets[i], blocks[i].size, blocks[i].size).setZero();
    EXPECT_EQ(offDiagonal.cwiseAbs().maxCoeff(), 0.0);
    const Eigen::MatrixXcd I = Eigen::MatrixXcd::Identity(M.rows(), M.cols());
    const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXcd>(I - M * delta).singularValues();
    EXPECT_LT(s(s.size() - 1), 1e-9 * s(0));
}

TEST(MuBounds, SingleComplexFullBlockIsTheLargestSingularValue) {
    std::mt19937 rng(1);
    const Eigen::MatrixXcd M = randomComplex(4, rng);
    const BlockStructure blocks{{Complex, 4}};
    const double sigma = maxSingularValue(M);
    EXPECT_NEAR(muUpperBound(M, blocks).bound, sigma, 1e-10 * sigma);
    const MuLowerBound lower = muLowerBound(M, blocks);
    EXPECT_NEAR(lower.bound, sigma, 1e-9 * sigma);
    expectCertificate(M, blocks, lower);
}

TEST(MuBounds, RankOneMatrixWithScalarComplexBlocks) {
    // For M = a b^H and scalar complex blocks, mu = sum |a_i| |b_i| (every eigenvalue phase can
    // be aligned), and the D-scaled upper bound is exact.
    Eigen::VectorXcd a(3), b(3);
    a << cd(1, 2), cd(-0.5, 0.1), cd(0.3, -0.7);
    b << cd(0.2, 1), cd(2, -1), cd(-1, 0.4);
    const Eigen::MatrixXcd M = a * b.adjoint();
    const double mu = (a.cwiseAbs().array() * b.cwiseAbs().array()).sum();
    const BlockStructure blocks{{Complex, 1}, {Complex, 1}, {Complex, 1}};
    EXPECT_NEAR(muUpperBound(M, blocks).bound / mu, 1.0, 1e-4);
    const MuLowerBound lower = muLowerBound(M, blocks);
    EXPECT_NEAR(lower.bound / mu, 1.0, 1e-8);
    expectCertificate(M, blocks, lower);
}

TEST(MuBounds, DiagonalMatrixWithScalarBlocksHasTheLargestEntry) {
    Eigen::MatrixXcd M = Eigen::MatrixXcd::Zero(3, 3);
    M.diagonal() << cd(0.5, 0.5), cd(-2, 0), cd(0, 1.5);
    const BlockStructure blocks{{Complex, 1}, {Complex, 1}, {Complex, 1}};
    EXPECT_NEAR(muUpperBound(M, blocks).bound, 2.0, 1e-6);
    EXPECT_NEAR(muLowerBound(M, blocks).bound, 2.0, 1e-12);
}

TEST(MuBounds, RepeatedRealScalarOnARealMatrixIsTheLargestRealEigenvalue) {
    // mu over delta*I of a real matrix = max |real eigenvalue| (here 3).
    Eigen::MatrixXcd M(2, 2);
    M << 1, 2, 0, -3;
    const BlockStructure repeated{{Real, 2}};
    const MuLowerBound lower = muLowerBound(M, repeated);
    EXPECT_NEAR(lower.bound, 3.0, 1e-12);
    expectCertificate(M, repeated, lower);
    // AB13MD bounds it as two independent reals: still an upper bound.
    EXPECT_GE(muUpperBound(M, repeated).bound, 3.0 * (1 - 1e-6));
}

TEST(MuBounds, SingleRealScalarOfAComplexNumberIsItsRealPartOnlyWhenReal) {
    // mu of a 1x1 real block is |m| when m is real and 0 otherwise.
    Eigen::MatrixXcd real(1, 1), complex(1, 1);
    real << -0.7;
    complex << cd(0.3, 0.4);
    const BlockStructure blocks{{Real, 1}};
    EXPECT_NEAR(muLowerBound(real, blocks).bound, 0.7, 1e-12);
    EXPECT_NEAR(muUpperBound(real, blocks).bound, 0.7, 1e-6);
    EXPECT_EQ(muLowerBound(complex, blocks).bound, 0.0);
    EXPECT_LT(muUpperBound(complex, blocks).bound, 1e-6);
}

TEST(MuBounds, UpperNeverBelowLowerOnRandomMixedProblems) {
    std::mt19937 rng(42);
    const std::vector<BlockStructure> structures{
        {{Complex, 1}, {Complex, 1}},
        {{Complex, 2}, {Complex, 1}, {Complex, 1}},
        {{Real, 1}, {Complex, 2}},
        {{Real, 2}, {Real, 1}, {Complex, 1}},
        {{Real, 1}, {Real, 1}, {Real, 1}},
    };
    for (std::size_t k = 0; k < structures.size(); ++k) {
        const auto& blocks = structures[k];
        const int n = static_cast<int>(structureSize(blocks));
        for (int trial = 0; trial < 8; ++trial) {
            Eigen::MatrixXcd M = randomComplex(n, rng);
            if (trial % 2 == 0) M = M.real().cast<cd>();  // real matrices (omega = 0) too
            const double upper = muUpperBound(M, blocks).bound;
            const MuLowerBound lower = muLowerBound(M, blocks);
            EXPECT_LE(lower.bound, upper * (1 + 1e-6)) << "structure " << k << " trial " << trial;
            EXPECT_LE(upper, maxSingularValue(M) * (1 + 1e-6));
            if (lower.bound > 0.0) expectCertificate(M, blocks, lower);
        }
    }
}

TEST(MuBounds, TwoComplexBlocksHaveNoGap) {
    // With at most three complex full blocks the D-scaled upper bound equals mu, so a good lower
    // bound must close the gap; this checks the power-type iteration reaches it.
    std::mt19937 rng(7);
    const BlockStructure blocks{{Complex, 2}, {Complex, 1}};
    for (int trial = 0; trial < 10; ++trial) {
        const Eigen::MatrixXcd M = randomComplex(3, rng);
        const double upper = muUpperBound(M, blocks).bound;
        EXPECT_NEAR(muLowerBound(M, blocks).bound / upper, 1.0, 1e-3) << "trial " << trial;
    }
}

TEST(MuBounds, WrongSizesAreRejected) {
    const Eigen::MatrixXcd M = Eigen::MatrixXcd::Identity(3, 3);
    EXPECT_THROW(muUpperBound(M, {{Complex, 2}}), std::invalid_argument);
    EXPECT_THROW(muLowerBound(M, {{Complex, 2}}), std::invalid_argument);
    EXPECT_THROW(muUpperBound(M, {}), std::invalid_argument);
    EXPECT_THROW(muUpperBound(M, {{Complex, 0}, {Complex, 3}}), std::invalid_argument);
}

}  // namespace
}  // namespace avcosim::robust
