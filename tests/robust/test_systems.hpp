// Small systems with known properties shared by the robust tests.
#pragma once

#include "core/lti/state_space.hpp"

#include <random>
#include <string>
#include <vector>

namespace avcosim::robust::testing {

// A matrix of independent standard normal real and imaginary parts.
inline Eigen::MatrixXcd randomComplex(int n, std::mt19937& rng) {
    std::normal_distribution<double> normal;
    Eigen::MatrixXcd m(n, n);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) m(i, j) = std::complex<double>(normal(rng), normal(rng));
    return m;
}

inline lti::StateSpace makeSystem(Eigen::MatrixXd A, Eigen::MatrixXd B, Eigen::MatrixXd C, Eigen::MatrixXd D) {
    lti::StateSpace sys;
    sys.A = std::move(A);
    sys.B = std::move(B);
    sys.C = std::move(C);
    sys.D = std::move(D);
    sys.validate();
    return sys;
}

// wn^2 / (s^2 + 2 zeta wn s + wn^2)
inline lti::StateSpace secondOrder(double wn, double zeta) {
    Eigen::MatrixXd A(2, 2), B(2, 1), C(1, 2), D(1, 1);
    A << 0, 1, -wn * wn, -2 * zeta * wn;
    B << 0, wn * wn;
    C << 1, 0;
    D << 0;
    return makeSystem(A, B, C, D);
}

// 1/(s + p[0]) with named signals: a model affine in one parameter.
inline lti::StateSpace lag(const std::vector<double>& p, std::string input, std::string output) {
    lti::StateSpace s = makeSystem(Eigen::MatrixXd::Constant(1, 1, -p[0]), Eigen::MatrixXd::Ones(1, 1),
                                   Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Zero(1, 1));
    s.inputs = {std::move(input)};
    s.outputs = {std::move(output)};
    return s;
}

// A random stable system: A shifted so that its spectral abscissa is -margin.
inline lti::StateSpace randomStable(int n, int m, int p, std::mt19937& rng, double margin = 0.05) {
    std::normal_distribution<double> normal;
    auto random = [&](int r, int c) {
        Eigen::MatrixXd x(r, c);
        for (int i = 0; i < r; ++i)
            for (int j = 0; j < c; ++j) x(i, j) = normal(rng);
        return x;
    };
    Eigen::MatrixXd A = random(n, n);
    const double abscissa = Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues().real().maxCoeff();
    A -= (abscissa + margin) * Eigen::MatrixXd::Identity(n, n);
    return makeSystem(A, random(n, m), random(p, n), random(p, m));
}

}  // namespace avcosim::robust::testing
