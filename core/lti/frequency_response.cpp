#include "core/lti/frequency_response.hpp"

#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>

namespace avcosim::lti {

Eigen::MatrixXcd freqResponse(const StateSpace& sys, double omega) {
    sys.validate();
    if (!std::isfinite(omega)) throw std::invalid_argument("freqResponse: frequency is not finite");
    const std::complex<double> point =
        sys.isDiscrete() ? std::exp(std::complex<double>(0.0, omega * sys.sampleTime)) : std::complex<double>(0.0, omega);
    const auto n = sys.states();
    const Eigen::MatrixXcd resolvent = point * Eigen::MatrixXcd::Identity(n, n) - sys.A.cast<std::complex<double>>();
    Eigen::PartialPivLU<Eigen::MatrixXcd> lu(resolvent);
    if (n > 0 && !(lu.rcond() > std::numeric_limits<double>::epsilon()))
        throw std::invalid_argument("freqResponse: omega = " + std::to_string(omega) + " rad/s is a pole of the system");
    const Eigen::MatrixXcd X = lu.solve(sys.B.cast<std::complex<double>>());
    return sys.C.cast<std::complex<double>>() * X + sys.D.cast<std::complex<double>>();
}

PeakGain sigmaMax(const StateSpace& sys, const std::vector<double>& omegas) {
    if (omegas.empty()) throw std::invalid_argument("sigmaMax: empty frequency grid");
    PeakGain peak{-1.0, 0.0};
    for (const double w : omegas) {
        const Eigen::MatrixXcd G = freqResponse(sys, w);
        const double s = G.size() == 0 ? 0.0 : Eigen::JacobiSVD<Eigen::MatrixXcd>(G).singularValues()(0);
        if (s > peak.value) peak = {s, w};
    }
    return peak;
}

std::vector<double> logspace(double lo, double hi, int n) {
    if (n < 2 || !std::isfinite(lo) || !std::isfinite(hi))
        throw std::invalid_argument("logspace: needs finite bounds and at least 2 points");
    std::vector<double> grid(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) grid[static_cast<std::size_t>(i)] = std::pow(10.0, lo + (hi - lo) * i / (n - 1));
    return grid;
}

}  // namespace avcosim::lti
