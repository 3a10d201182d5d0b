// Frequency response G(jw) = C (jw I - A)^-1 B + D of a continuous-time system, evaluated at
// many frequencies: A is reduced once to upper Hessenberg form so that each frequency costs
// O(n^2) per input instead of a full O(n^3) factorisation.
#pragma once

#include "core/lti/state_space.hpp"

#include <complex>

namespace avcosim::robust {

class FrequencyResponse {
public:
    explicit FrequencyResponse(const lti::StateSpace& sys);

    // G(j omega); omega = +infinity gives D. Throws std::domain_error when j omega is a pole
    // to working precision.
    Eigen::MatrixXcd at(double omega) const;
    // Largest singular value of G(j omega).
    double maxSingularValue(double omega) const;

    Eigen::Index outputs() const { return D_.rows(); }
    Eigen::Index inputs() const { return D_.cols(); }

private:
    Eigen::MatrixXd H_;   // Q^T A Q, upper Hessenberg
    Eigen::MatrixXd Bq_;  // Q^T B
    Eigen::MatrixXd Cq_;  // C Q
    Eigen::MatrixXd D_;
};

// Largest singular value of a complex matrix (0 for an empty one).
double maxSingularValue(const Eigen::MatrixXcd& m);

}  // namespace avcosim::robust
