#include "core/robust/magnitude_fit.hpp"

#include "core/lti/interconnect.hpp"
#include "core/lti/transfer_function.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <stdexcept>

namespace avcosim::robust {

namespace {

using Eigen::Index;
using Eigen::VectorXd;

// Parameters: theta(0) = ln g, then per second-order section ln(zeta, omega) of its numerator and
// of its denominator (s^2 + 2 zeta omega s + omega^2), then for an odd order ln(z, p). Everything
// positive by construction, and damping and corner bounded directly.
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

// ln |s^2 + 2 zeta omega s + omega^2| at s = j w, and its derivatives with respect to ln zeta and
// ln omega.
double sectionLogMagnitude(double lnZeta, double lnOmega, double w, double& dZeta, double& dOmega) {
    const double omega = std::exp(lnOmega);
    double d1, d0;
    const double value = quadraticLogMagnitude(2.0 * std::exp(lnZeta) * omega, omega * omega, w, d1, d0);
    dZeta = d1;
    dOmega = d1 + 2.0 * d0;
    return value;
}

// The data fitted: frequencies, ln of the magnitudes, and the weight of each point.
struct Data {
    VectorXd w, logTarget, weight;
};

// Weighted residuals r_k = weight_k (ln |d(j w_k)| - ln m_k) and their Jacobian.
void evaluate(const Model& model, const VectorXd& theta, const Data& data, VectorXd& r, Eigen::MatrixXd& J) {
    const VectorXd& w = data.w;
    const Index n = w.size();
    r.resize(n);
    J.setZero(n, model.size());
    for (Index k = 0; k < n; ++k) {
        double value = theta(0);
        J(k, 0) = 1.0;
        for (int s = 0; s < model.sections; ++s) {
            const Index at = 1 + 4 * s;
            double d1, d0;
            value += sectionLogMagnitude(theta(at), theta(at + 1), w(k), d1, d0);
            J(k, at) = d1;
            J(k, at + 1) = d0;
            value -= sectionLogMagnitude(theta(at + 2), theta(at + 3), w(k), d1, d0);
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
        r(k) = data.weight(k) * (value - data.logTarget(k));
        J.row(k) *= data.weight(k);
    }
}

// Box for the parameters: corners within a decade of the grid and damping ratios within [0.1, 100],
// so that nothing is extrapolated far beyond the data and no narrow resonance or notch falls
// between grid points (a D-scale with a huge gain there would ruin the scaled plant).
constexpr double kMinDamping = 0.1, kMaxDamping = 100.0;

struct Box {
    VectorXd lower, upper;
};

Box cornerBox(const Model& model, const VectorXd& w) {
    const double positiveMin = (w.array() > 0.0).any() ? (w.array() > 0.0).select(w, w.maxCoeff()).minCoeff() : 1.0;
    const double lo = std::log(positiveMin / 10.0), hi = std::log(std::max(w.maxCoeff(), positiveMin) * 10.0);
    Box box{VectorXd::Constant(model.size(), -50.0), VectorXd::Constant(model.size(), 50.0)};
    for (int s = 0; s < model.sections; ++s)
        for (const Index at : {Index(1 + 4 * s), Index(3 + 4 * s)}) {
            box.lower(at) = std::log(kMinDamping);
            box.upper(at) = std::log(kMaxDamping);
            box.lower(at + 1) = lo;
            box.upper(at + 1) = hi;
        }
    if (model.firstOrder) {
        box.lower.tail(2).setConstant(lo);
        box.upper.tail(2).setConstant(hi);
    }
    return box;
}

// Levenberg-Marquardt on the sum of squared log errors, projected on the box.
VectorXd levenbergMarquardt(const Model& model, VectorXd theta, const Data& data, const Box& box) {
    VectorXd r;
    Eigen::MatrixXd J;
    evaluate(model, theta, data, r, J);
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
        evaluate(model, trial, data, rt, Jt);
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
            theta(at) = theta(at + 2) = std::log(zeta);
            theta(at + 1) = theta(at + 3) = lnW;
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
        auto quadratic = [&](Index i) {
            const double omega = std::exp(theta(i + 1));
            return std::vector<double>{1.0, 2.0 * std::exp(theta(i)) * omega, omega * omega};
        };
        d = lti::series(d, lti::tf(quadratic(at), quadratic(at + 2)));
    }
    if (model.firstOrder) {
        const Index at = 1 + 4 * model.sections;
        d = lti::series(d, lti::tf({1.0, std::exp(theta(at))}, {1.0, std::exp(theta(at + 1))}));
    }
    d.inputs.clear();
    d.outputs.clear();
    return d;
}

// theta of `model` extended by one neutral section (zeros equal to poles) at `omega`: the
// lower-order fit as the starting point of the next order of the same parity.
VectorXd withNeutralSection(const Model& lower, const VectorXd& theta, double omega) {
    VectorXd extended(lower.size() + 4);
    const Index sectionsEnd = 1 + 4 * lower.sections;
    extended.head(sectionsEnd) = theta.head(sectionsEnd);
    extended.segment(sectionsEnd, 4) << std::log(0.7), std::log(omega), std::log(0.7), std::log(omega);
    if (lower.firstOrder) extended.tail(2) = theta.tail(2);
    return extended;
}

Data checkedData(const std::vector<double>& frequencies, const std::vector<double>& magnitudes,
                 const std::vector<double>& weights, int order) {
    if (frequencies.empty() || frequencies.size() != magnitudes.size())
        throw std::invalid_argument("fitMagnitude: needs as many magnitudes as frequencies, at least one");
    if (!weights.empty() && weights.size() != frequencies.size())
        throw std::invalid_argument("fitMagnitude: needs as many weights as frequencies, or none");
    if (order < 0) throw std::invalid_argument("fitMagnitude: negative order");
    const Index n = static_cast<Index>(frequencies.size());
    Data data{VectorXd(n), VectorXd(n), VectorXd::Ones(n)};
    for (Index k = 0; k < n; ++k) {
        if (!(frequencies[k] >= 0.0) || !std::isfinite(frequencies[k]) || !(magnitudes[k] > 0.0) ||
            !std::isfinite(magnitudes[k]))
            throw std::invalid_argument("fitMagnitude: frequencies must be finite and >= 0, magnitudes finite and > 0");
        data.w(k) = frequencies[k];
        data.logTarget(k) = std::log(magnitudes[k]);
        if (!weights.empty()) data.weight(k) = weights[k];
    }
    if (!(data.weight.array() >= 0.0).all() || !data.weight.allFinite() || !(data.weight.maxCoeff() > 0.0))
        throw std::invalid_argument("fitMagnitude: weights must be finite, >= 0 and not all zero");
    data.weight /= data.weight.maxCoeff();
    return data;
}

struct Fitted {
    VectorXd theta;
    VectorXd residuals;
};

// The best of the standard starts and `warmStart` (when given).
Fitted fitFromStarts(const Model& model, const Data& data, const VectorXd* warmStart) {
    const Box box = cornerBox(model, data.w);
    std::mt19937 rng(12345);
    std::vector<VectorXd> starts;
    const double meanLog = data.weight.dot(data.logTarget) / data.weight.sum();
    for (const double zeta : {0.7, 0.2, 1.5}) {
        for (const double jitter : {0.3, 1.0}) starts.push_back(start(model, data.w, meanLog, zeta, jitter, rng));
        if (model.size() == 1) break;
    }
    if (warmStart) starts.push_back(*warmStart);
    Fitted best;
    double bestCost = std::numeric_limits<double>::infinity();
    for (const VectorXd& initial : starts) {
        VectorXd theta = levenbergMarquardt(model, initial.cwiseMax(box.lower).cwiseMin(box.upper), data, box);
        VectorXd r;
        Eigen::MatrixXd J;
        evaluate(model, theta, data, r, J);
        if (r.squaredNorm() < bestCost) {
            bestCost = r.squaredNorm();
            best = {std::move(theta), std::move(r)};
        }
    }
    return best;
}

MagnitudeFit result(const Model& model, const Fitted& fitted) {
    MagnitudeFit fit;
    fit.system = realize(model, fitted.theta);
    fit.order = 2 * model.sections + (model.firstOrder ? 1 : 0);
    fit.maxLog10Error = fitted.residuals.cwiseAbs().maxCoeff() / std::log(10.0);
    fit.rmsLog10Error = std::sqrt(fitted.residuals.squaredNorm() / fitted.residuals.size()) / std::log(10.0);
    return fit;
}

}  // namespace

MagnitudeFit fitMagnitude(const std::vector<double>& frequencies, const std::vector<double>& magnitudes, int order,
                          const std::vector<double>& weights) {
    const Data data = checkedData(frequencies, magnitudes, weights, order);
    const Model model{order / 2, order % 2 == 1};
    return result(model, fitFromStarts(model, data, nullptr));
}

MagnitudeFit fitMagnitudeUpToOrder(const std::vector<double>& frequencies, const std::vector<double>& magnitudes,
                                   int maxOrder, double tolerance, const std::vector<double>& weights) {
    if (maxOrder < 0) throw std::invalid_argument("fitMagnitudeUpToOrder: negative maximum order");
    const Data data = checkedData(frequencies, magnitudes, weights, 0);
    // Each order starts also from the fit two orders below plus a section where that fit is worst,
    // so that a higher order never fits worse than a lower one of the same parity.
    std::vector<Fitted> byOrder;
    MagnitudeFit best;
    for (int order = 0; order <= maxOrder; ++order) {
        const Model model{order / 2, order % 2 == 1};
        std::optional<VectorXd> warm;
        if (order >= 2) {
            const Fitted& lower = byOrder[order - 2];
            Index worst = 0;
            lower.residuals.cwiseAbs().maxCoeff(&worst);
            warm = withNeutralSection(Model{(order - 2) / 2, order % 2 == 1}, lower.theta, std::max(data.w(worst), 1e-6));
        }
        byOrder.push_back(fitFromStarts(model, data, warm ? &*warm : nullptr));
        MagnitudeFit fit = result(model, byOrder.back());
        if (order == 0 || fit.maxLog10Error < best.maxLog10Error) best = std::move(fit);
        if (best.maxLog10Error <= tolerance) break;
    }
    return best;
}

}  // namespace avcosim::robust
