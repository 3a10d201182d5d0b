#include "magnitude_fit.hpp"

#include "lti/interconnect.hpp"
#include "lti/transfer_function.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace avcosim::robust {

namespace {

using Eigen::Index;
using Eigen::VectorXd;

// Parameters: theta(0) = ln g, then per second-order section ln(a1, a0, b1, b0), then for an odd
// order ln(z, p). Everything positive by construction.
struct Model {
    int sections = 0;
    bool firstOrder = false;
    Index size() const { return 1 + 4 * sections + (firstOrder ? 2 : 0); }
};

// ln |section(j w)| terms and their derivatives with respect to the ln-coefficients.
double quadraticLogMagnitude(double c1, double c0, double w, double& dc1, double& dc0) {
    const double re = c0 - w * w, im = c1 * w, q = re * re + im * im;
    dc1 = im * im / q;       // d/d ln c1 of 0.5 ln q
    dc0 = c0 * re / q;       // d/d ln c0
    return 0.5 * std::log(q);
}

// Residuals r_k = ln |d(j w_k)| - ln m_k and their Jacobian.
void evaluate(const Model& model, const VectorXd& theta, const VectorXd& w, const VectorXd& logTarget, VectorXd& r,
              Eigen::MatrixXd& J) {
    const Index n = w.size();
    r.resize(n);
    J.setZero(n, model.size());
    for (Index k = 0; k < n; ++k) {
        double value = theta(0);
        J(k, 0) = 1.0;
        for (int s = 0; s < model.sections; ++s) {
            const Index at = 1 + 4 * s;
            double d1, d0;
            value += quadraticLogMagnitude(std::exp(theta(at)), std::exp(theta(at + 1)), w(k), d1, d0);
            J(k, at) = d1;
            J(k, at + 1) = d0;
            value -= quadraticLogMagnitude(std::exp(theta(at + 2)), std::exp(theta(at + 3)), w(k), d1, d0);
            J(k, at + 2) = -d1;
            J(k, at + 3) = -d0;
        }
        if (model.firstOrder) {
            const Index at = 1 + 4 * model.sections;
            const double z = std::exp(theta(at)), p = std::exp(theta(at + 1));
            value += 0.5 * std::log(w(k) * w(k) + z * z) - 0.5 * std::log(w(k) * w(k) + p * p);
            J(k, at) = z * z / (w(k) * w(k) + z * z);
            J(k, at + 1) = -p * p / (w(k) * w(k) + p * p);
        }
        r(k) = value - logTarget(k);
    }
}

// Box for the ln-coefficients: corners (sqrt(a0), a1 / 2zeta, z, p) within a decade of the grid and
// damping ratios within [0.01, 100], so that nothing is extrapolated far beyond the data (a D-scale
// with a huge high-frequency gain would ruin the conditioning of the scaled plant).
struct Box {
    VectorXd lower, upper;
};

Box cornerBox(const Model& model, const VectorXd& w) {
    const double positiveMin = (w.array() > 0.0).any() ? (w.array() > 0.0).select(w, w.maxCoeff()).minCoeff() : 1.0;
    const double lo = std::log(positiveMin / 10.0), hi = std::log(std::max(w.maxCoeff(), positiveMin) * 10.0);
    Box box{VectorXd::Constant(model.size(), -50.0), VectorXd::Constant(model.size(), 50.0)};
    for (int s = 0; s < model.sections; ++s)
        for (const Index at : {Index(1 + 4 * s), Index(3 + 4 * s)}) {
            box.lower(at) = std::log(2.0 * 0.01) + lo;  // a1 = 2 zeta wn
            box.upper(at) = std::log(2.0 * 100.0) + hi;
            box.lower(at + 1) = 2.0 * lo;  // a0 = wn^2
            box.upper(at + 1) = 2.0 * hi;
        }
    if (model.firstOrder) {
        box.lower.tail(2).setConstant(lo);
        box.upper.tail(2).setConstant(hi);
    }
    return box;
}

// Levenberg-Marquardt on the sum of squared log errors, projected on the box.
VectorXd levenbergMarquardt(const Model& model, VectorXd theta, const VectorXd& w, const VectorXd& logTarget, const Box& box) {
    VectorXd r;
    Eigen::MatrixXd J;
    evaluate(model, theta, w, logTarget, r, J);
    double cost = r.squaredNorm(), lambda = 1e-3;
    for (int it = 0; it < 300 && lambda < 1e12; ++it) {
        const Eigen::MatrixXd H = J.transpose() * J;
        const VectorXd g = J.transpose() * r;
        Eigen::MatrixXd damped = H;
        damped.diagonal() += lambda * (H.diagonal().array() + 1e-12).matrix();
        VectorXd trial = theta - damped.ldlt().solve(g);
        trial = trial.cwiseMax(box.lower).cwiseMin(box.upper);
        VectorXd rt;
        Eigen::MatrixXd Jt;
        evaluate(model, trial, w, logTarget, rt, Jt);
        const double trialCost = rt.squaredNorm();
        if (std::isfinite(trialCost) && trialCost < cost) {
            const bool converged = cost - trialCost < 1e-14 * (1.0 + cost);
            theta = std::move(trial);
            r = std::move(rt);
            J = std::move(Jt);
            cost = trialCost;
            lambda = std::max(lambda / 3.0, 1e-12);
            if (converged) break;
        } else {
            lambda *= 4.0;
        }
    }
    return theta;
}

// Starting point: zeros equal to poles (a constant d), natural frequencies spread over the grid
// and damping `zeta`, perturbed by `jitter` (log units) to leave the symmetric start.
VectorXd start(const Model& model, const VectorXd& w, double meanLog, double zeta, double jitter, std::mt19937& rng) {
    std::normal_distribution<double> normal(0.0, jitter);
    VectorXd theta(model.size());
    theta(0) = meanLog;
    const double lo = std::log(std::max(w.minCoeff(), 1e-6)), hi = std::log(w.maxCoeff());
    const int corners = model.sections + (model.firstOrder ? 1 : 0);
    for (int c = 0; c < corners; ++c) {
        const double lnW = lo + (hi - lo) * (c + 1.0) / (corners + 1.0);
        if (c < model.sections) {
            const Index at = 1 + 4 * c;
            theta(at) = theta(at + 2) = std::log(2.0 * zeta) + lnW;
            theta(at + 1) = theta(at + 3) = 2.0 * lnW;
            for (int j = 0; j < 4; ++j) theta(at + j) += normal(rng);
        } else {
            const Index at = 1 + 4 * model.sections;
            theta(at) = lnW + normal(rng);
            theta(at + 1) = lnW + normal(rng);
        }
    }
    return theta;
}

lti::StateSpace realize(const Model& model, const VectorXd& theta) {
    lti::StateSpace d = lti::staticGain(Eigen::MatrixXd::Constant(1, 1, std::exp(theta(0))));
    for (int s = 0; s < model.sections; ++s) {
        const Index at = 1 + 4 * s;
        d = lti::series(d, lti::tf({1.0, std::exp(theta(at)), std::exp(theta(at + 1))},
                                   {1.0, std::exp(theta(at + 2)), std::exp(theta(at + 3))}));
    }
    if (model.firstOrder) {
        const Index at = 1 + 4 * model.sections;
        d = lti::series(d, lti::tf({1.0, std::exp(theta(at))}, {1.0, std::exp(theta(at + 1))}));
    }
    d.inputs.clear();
    d.outputs.clear();
    return d;
}

}  // namespace

MagnitudeFit fitMagnitude(const std::vector<double>& frequencies, const std::vector<double>& magnitudes, int order) {
    if (frequencies.empty() || frequencies.size() != magnitudes.size())
        throw std::invalid_argument("fitMagnitude: needs as many magnitudes as frequencies, at least one");
    if (order < 0) throw std::invalid_argument("fitMagnitude: negative order");
    const Index n = static_cast<Index>(frequencies.size());
    VectorXd w(n), logTarget(n);
    for (Index k = 0; k < n; ++k) {
        if (!(frequencies[k] >= 0.0) || !std::isfinite(frequencies[k]) || !(magnitudes[k] > 0.0) ||
            !std::isfinite(magnitudes[k]))
            throw std::invalid_argument("fitMagnitude: frequencies must be finite and >= 0, magnitudes finite and > 0");
        w(k) = frequencies[k];
        logTarget(k) = std::log(magnitudes[k]);
    }
    const Model model{order / 2, order % 2 == 1};
    const Box box = cornerBox(model, w);
    std::mt19937 rng(12345);
    VectorXd best;
    double bestCost = std::numeric_limits<double>::infinity();
    for (const double zeta : {0.7, 0.2, 1.5}) {
        for (const double jitter : {0.3, 1.0}) {
            const VectorXd initial = start(model, w, logTarget.mean(), zeta, jitter, rng).cwiseMax(box.lower).cwiseMin(box.upper);
            VectorXd theta = levenbergMarquardt(model, initial, w, logTarget, box);
            VectorXd r;
            Eigen::MatrixXd J;
            evaluate(model, theta, w, logTarget, r, J);
            if (r.squaredNorm() < bestCost) {
                bestCost = r.squaredNorm();
                best = theta;
            }
        }
        if (order == 0) break;
    }
    VectorXd r;
    Eigen::MatrixXd J;
    evaluate(model, best, w, logTarget, r, J);
    MagnitudeFit fit;
    fit.system = realize(model, best);
    fit.order = order;
    fit.maxLog10Error = r.cwiseAbs().maxCoeff() / std::log(10.0);
    fit.rmsLog10Error = std::sqrt(r.squaredNorm() / n) / std::log(10.0);
    return fit;
}

MagnitudeFit fitMagnitudeUpToOrder(const std::vector<double>& frequencies, const std::vector<double>& magnitudes,
                                   int maxOrder, double tolerance) {
    if (maxOrder < 0) throw std::invalid_argument("fitMagnitudeUpToOrder: negative maximum order");
    MagnitudeFit best;
    for (int order = 0; order <= maxOrder; ++order) {
        MagnitudeFit fit = fitMagnitude(frequencies, magnitudes, order);
        if (order == 0 || fit.maxLog10Error < best.maxLog10Error) best = std::move(fit);
        if (best.maxLog10Error <= tolerance) break;
    }
    return best;
}

}  // namespace avcosim::robust
