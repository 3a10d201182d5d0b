#include "core/robust/perturbation_realization.hpp"

#include "core/lti/interconnect.hpp"
#include "core/lti/loop_closure.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace avcosim::robust {

namespace {

using cd = std::complex<double>;

// A SISO system of constant magnitude |c| over frequency whose value at j omega is c: a signed
// first-order all-pass k (a - s)/(a + s), or a constant when c is real.
lti::StateSpace scalarInterpolant(cd c, double omega) {
    const double magnitude = std::abs(c), phase = std::arg(c);
    const double realTolerance = 1e-12;
    if (magnitude == 0.0 || std::abs(std::sin(phase)) <= realTolerance)
        return lti::staticGain(Eigen::MatrixXd::Constant(1, 1, magnitude == 0.0 ? 0.0 : c.real()));
    // The all-pass has phase -2 atan(omega / a) in (-pi, 0); its negative covers (0, pi).
    const double sign = phase < 0.0 ? 1.0 : -1.0;
    const double halfLag = phase < 0.0 ? -0.5 * phase : 0.5 * (std::numbers::pi - phase);
    const double a = omega / std::tan(halfLag);
    const double k = sign * magnitude;
    lti::StateSpace s;  // k (-1 + 2a / (s + a))
    s.A = Eigen::MatrixXd::Constant(1, 1, -a);
    s.B = Eigen::MatrixXd::Constant(1, 1, 2.0 * a);
    s.C = Eigen::MatrixXd::Constant(1, 1, k);
    s.D = Eigen::MatrixXd::Constant(1, 1, -k);
    return s;
}

// Entries of `values` interpolated side by side: a diagonal system.
lti::StateSpace diagonalInterpolant(const Eigen::VectorXcd& values, double omega) {
    std::vector<lti::StateSpace> entries;
    for (Eigen::Index i = 0; i < values.size(); ++i) entries.push_back(scalarInterpolant(values(i), omega));
    lti::StateSpace d = lti::append(entries);
    d.inputs.clear();
    d.outputs.clear();
    return d;
}

}  // namespace

lti::StateSpace interpolatingAllPass(const Eigen::MatrixXcd& delta, double omega) {
    if (!delta.allFinite() || delta.size() == 0) throw std::invalid_argument("interpolatingAllPass: empty or non-finite delta");
    if (!(omega >= 0.0) || !std::isfinite(omega)) throw std::invalid_argument("interpolatingAllPass: omega must be finite and >= 0");
    const Eigen::Index p = delta.rows(), m = delta.cols();
    const double scale = delta.cwiseAbs().maxCoeff();
    if (scale == 0.0) return lti::staticGain(Eigen::MatrixXd::Zero(p, m));
    if (omega == 0.0) {
        if (delta.imag().cwiseAbs().maxCoeff() > 1e-12 * scale)
            throw std::invalid_argument("interpolatingAllPass: a real system is real at omega = 0, delta is complex");
        return lti::staticGain(delta.real());
    }
    const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(delta, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const Eigen::VectorXd& sigma = svd.singularValues();
    if (sigma.size() > 1 && sigma(1) > 1e-9 * sigma(0))
        throw std::invalid_argument("interpolatingAllPass: delta has rank above one (second singular value " +
                                    std::to_string(sigma(1)) + ")");
    // delta = sigma_1 u v^H: v(s)^H sums the inputs, u(s) spreads the result.
    const lti::StateSpace rowPart = lti::series(diagonalInterpolant(svd.matrixV().col(0).conjugate(), omega),
                                                lti::staticGain(sigma(0) * Eigen::MatrixXd::Ones(1, m)));
    const lti::StateSpace columnPart =
        lti::series(lti::staticGain(Eigen::MatrixXd::Ones(p, 1)), diagonalInterpolant(svd.matrixU().col(0), omega));
    lti::StateSpace result = lti::series(rowPart, columnPart);
    result.inputs.clear();
    result.outputs.clear();
    return result;
}

UncertainValues realizePerturbation(const UncertainSystem& system, const Eigen::MatrixXcd& delta, double omega) {
    const Eigen::Index n = system.deltaChannels();
    if (delta.rows() != n || delta.cols() != n)
        throw std::invalid_argument("realizePerturbation: delta must be " + std::to_string(n) + "x" + std::to_string(n));
    UncertainValues values;
    Eigen::Index at = 0;
    for (const auto& e : system.elements()) {
        const Eigen::MatrixXcd block = delta.block(at, at, e.size, e.size);
        if (e.kind == UncertaintyKind::RealParameter) {
            const double scalar = block.diagonal().real().mean();
            const Eigen::MatrixXcd expected = scalar * Eigen::MatrixXcd::Identity(e.size, e.size);
            if ((block - expected).cwiseAbs().maxCoeff() > 1e-9 * (1.0 + std::abs(scalar)))
                throw std::invalid_argument("realizePerturbation: the block of real parameter '" + e.name +
                                            "' is not a real scalar times the identity");
            values[e.name] = e.valueAt(scalar);
        } else {
            values[e.name] = interpolatingAllPass(e.bound * block, omega);
        }
        at += e.size;
    }
    return values;
}

}  // namespace avcosim::robust
