#include "core/adaptive/fast_rls.hpp"

#include "core/adaptive/vector_ops.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace avcosim::adaptive {

namespace {
// Feedback of the difference of the two backward prediction errors into the backward predictor's
// update, its energy and the conversion factor of the backward step (Slock and Kailath's scheme,
// in the form of Diniz, Adaptive Filtering, algorithm 8.2). They proposed 1.5 and 2.5 for the
// first two; in this project's runs of 2 * 10^6 samples (orders 16, 64, 300; lambda 1, 0.9999,
// 0.999; AR(2) noise with poles at radius 0.9975, two or six tones in 1e-4 or 1e-3 noise) 2 and 2
// kept every lambda = 1 case and more lambda < 1 cases stable than 1.5 and 2.5 did.
constexpr double kPredictorFeedback = 2.0, kEnergyFeedback = 2.0, kConversionFeedback = 1.0;

void fill(std::vector<double>& v, double value) { std::fill(v.begin(), v.end(), value); }
}  // namespace

FastRls::FastRls(const RlsOptions& options)
    : lambda_(checkedRlsOptions(options, "fast RLS").forgettingFactor),
      priorPrecision_(1.0 / options.initialInverseCovariance),
      inputs_(options.order + 1),
      nextGain_(options.order),
      forwardGain_(options.order),
      guard_("fast RLS", options.divergenceBound) {
    const std::size_t n = options.order;
    for (auto* v : {&state_.weights, &state_.gain, &state_.history, &state_.historyGain}) v->resize(n);
    state_.forward.resize(n + 1);
    state_.backward.resize(n + 1);
    reset();
}

void FastRls::reset() {
    for (auto* v : {&state_.weights, &state_.gain, &state_.forward, &state_.backward, &state_.history,
                    &state_.historyGain})
        fill(*v, 0.0);
    state_.forward.front() = 1.0;
    state_.backward.back() = 1.0;
    // The prior of the order-(N+1) problem, diag(1, ..., lambda^-N) / p0: its first and last
    // diagonal entries are the prediction-error energies before any data.
    state_.forwardEnergy = priorPrecision_;
    state_.backwardEnergy = priorPrecision_ * std::pow(lambda_, -double(order()));
    state_.conversion = 1.0;
    state_.historyWeight = 0.0;
    state_.updates = 0;
    inputs_.clear();
    guard_.reset();
}

void FastRls::observe(double x) {
    if (state_.updates > 0) throw std::logic_error("fast RLS: observe() after the first update");
    if (guard_.acceptInput(x, "input")) inputs_.push(x);
}

void FastRls::startFromHistory() {
    const auto psi = inputs_.window().first(order());
    if (std::all_of(psi.begin(), psi.end(), [](double v) { return v == 0.0; })) return;
    FastRlsState& s = state_;
    // With no row yet, P = Pi^-1 = p0 diag(lambda^k): the gain and conversion factor of psi.
    double lambdaPower = 1.0, gainDotPsi = 0.0;
    for (std::size_t k = 0; k < order(); ++k, lambdaPower *= lambda_) {
        s.history[k] = psi[k];
        s.gain[k] = lambdaPower * psi[k] / priorPrecision_;
        gainDotPsi += s.gain[k] * psi[k];
    }
    s.conversion = 1.0 / (1.0 + gainDotPsi);
    s.historyGain = s.gain;  // P(0) psi
    s.historyWeight = 1.0;   // psi psi^T enters the forward problem from the second update on
}

std::span<const double> FastRls::forwardProblemGain(double& conversion) {
    FastRlsState& s = state_;
    conversion = s.conversion;
    if (s.updates == 0 || s.historyWeight == 0.0) return s.gain;
    // The forward problem's covariance is R(n-2) + t psi psi^T (t = lambda^(n-2)); by
    // Sherman-Morrison its gain is c(n-1) - t (P psi)(P psi)^T phi(n-1) / (lambda (1 + t psi^T P psi)).
    const auto previous = asVector(inputs_.window().first(order()));  // phi(n-1)
    auto p = asVector(std::span<double>(s.historyGain));
    const auto c = asVector(std::span<const double>(s.gain));
    auto forward = asVector(std::span<double>(forwardGain_));
    const double t = s.historyWeight;
    const double pDotPhi = p.dot(previous);
    const double coefficient = t * pDotPhi / (lambda_ * (1.0 + t * asVector(std::span<const double>(s.history)).dot(p)));
    forward = c - coefficient * p;
    conversion = 1.0 / (1.0 + forward.dot(previous));
    // P(n-1) psi = (P(n-2) psi - gamma(n-1) c(n-1) phi(n-1)^T P(n-2) psi) / lambda: the Riccati step
    // applied to psi, in its closed-loop form (errors in P psi decay with those of P).
    p = (p - (s.conversion * pDotPhi) * c) / lambda_;
    s.historyWeight = t * lambda_;
    return forwardGain_;
}

double FastRls::update(double newestInput, double desired) {
    if (!guard_.acceptInput(newestInput, "input") || !guard_.acceptInput(desired, "desired signal")) return 0.0;
    guard_.countUpdate();
    FastRlsState& s = state_;
    if (s.updates == 0) startFromHistory();
    double forwardConversion = 1.0;
    const auto forwardGain = asVector(forwardProblemGain(forwardConversion));
    if (!guard_.acceptPositive(forwardConversion, "forward conversion factor")) return 0.0;
    ++s.updates;

    const auto n = Eigen::Index(order());
    inputs_.push(newestInput);
    const auto phi = asVector(inputs_.window());  // x(n) ... x(n-N)
    auto forward = asVector(std::span<double>(s.forward));
    auto backward = asVector(std::span<double>(s.backward));
    auto gain = asVector(std::span<double>(s.gain));  // c(n-1) on entry, c(n) on exit
    auto next = asVector(std::span<double>(nextGain_));
    const double lambda = lambda_;

    // Forward prediction of x(n) from x(n-1) ... x(n-N).
    const double forwardError = forward.dot(phi);                     // a priori
    const double forwardPosterior = forwardConversion * forwardError;  // a posteriori
    const double forwardStep = forwardError / (lambda * s.forwardEnergy);
    // The order-(N+1) gain is [0; forward gain] + forwardStep a(n-1); its first N entries go to
    // `next`, its last one gives the backward error as the gain sees it.
    const double lastFromGain = forwardGain(n - 1) + forwardStep * forward(n);
    next(0) = forwardStep;
    next.tail(n - 1) = forwardGain.head(n - 1) + forwardStep * forward.segment(1, n - 1);
    const double extendedConversionInverse = 1.0 / forwardConversion + forwardStep * forwardError;
    s.forwardEnergy = lambda * s.forwardEnergy + forwardPosterior * forwardError;
    forward.tail(n) -= forwardPosterior * forwardGain;

    // Backward prediction of x(n-N) from x(n) ... x(n-N+1), the error computed twice.
    const double scaledBackwardEnergy = lambda * s.backwardEnergy;
    const double backwardFromPredictor = backward.dot(phi);
    const double backwardFromGain = scaledBackwardEnergy * lastFromGain;
    const auto mixed = [&](double feedback) {
        return backwardFromGain + feedback * (backwardFromPredictor - backwardFromGain);
    };
    const double conversionInverse = extendedConversionInverse - lastFromGain * mixed(kConversionFeedback);
    if (!guard_.acceptPositive(s.forwardEnergy, "forward prediction-error energy") ||
        !guard_.acceptPositive(conversionInverse, "inverse conversion factor"))
        return 0.0;
    const double backwardError = mixed(kEnergyFeedback);
    s.backwardEnergy = scaledBackwardEnergy + backwardError * backwardError / conversionInverse;
    if (!guard_.acceptPositive(s.backwardEnergy, "backward prediction-error energy")) return 0.0;
    gain = next - lastFromGain * backward.head(n);
    backward.head(n) -= (mixed(kPredictorFeedback) / conversionInverse) * gain;
    // The conversion factor of this sample from its definition, 1 / (1 + c . phi): N more
    // multiply-adds, and no recursion left to carry its rounding errors.
    const double conversionInverseFromGain = 1.0 + gain.dot(phi.head(n));
    if (!guard_.acceptPositive(conversionInverseFromGain, "inverse conversion factor")) return 0.0;
    s.conversion = 1.0 / conversionInverseFromGain;

    // The joint process: w(n) = w(n-1) + gamma(n) c(n) e(n).
    auto weights = asVector(std::span<double>(s.weights));
    const double prediction = weights.dot(phi.head(n));
    if (!guard_.acceptOutput(prediction)) return 0.0;
    const double error = desired - prediction;
    weights += (s.conversion * error) * gain;
    if (!guard_.acceptWeights(weights.norm())) return 0.0;
    return error;
}

}  // namespace avcosim::adaptive
