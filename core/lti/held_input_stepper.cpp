#include "core/lti/held_input_stepper.hpp"

#include <cmath>
#include <stdexcept>

namespace avcosim::lti {

HeldInputStepper::HeldInputStepper(StateSpace system) : system_(std::move(system)) {
    system_.validate();
    for (const auto* m : {&system_.A, &system_.B, &system_.C, &system_.D})
        if (!m->allFinite()) throw std::invalid_argument("HeldInputStepper: the system holds NaN or Inf");
    x_ = Eigen::VectorXd::Zero(system_.states());
    next_ = x_;
}

long HeldInputStepper::samplesPerStep(double h) const {
    if (!system_.isDiscrete()) return 1;
    const double T = system_.sampleTime;
    const double k = std::round(h / T);
    // Rounding of the master's grid is accepted, a fraction of a sample is not.
    if (k < 1.0 || std::abs(h - k * T) > 1e-9 * h)
        throw std::invalid_argument("communication step " + std::to_string(h) +
                                    " s is not a whole number of the discrete controller's samples (sample_time " +
                                    std::to_string(T) + " s)");
    return static_cast<long>(k);
}

void HeldInputStepper::prepare(double h) {
    if (!(h > 0.0) || !std::isfinite(h))
        throw std::invalid_argument("communication step " + std::to_string(h) + " is not positive");
    // A master's grid may hand over steps that differ from the prepared one by rounding only.
    if (std::abs(h - preparedStep_) <= 1e-12 * h) return;
    if (!system_.isDiscrete()) {
        const StateSpace d = discretizeZoh(system_, h);
        phi_ = d.A;
        gamma_ = d.B;
    } else {
        // k samples with the input held: Phi = Ad^k, Gamma = (Ad^(k-1) + ... + I) Bd.
        const long k = samplesPerStep(h);
        phi_ = Eigen::MatrixXd::Identity(system_.states(), system_.states());
        gamma_ = Eigen::MatrixXd::Zero(system_.states(), system_.inputCount());
        for (long i = 0; i < k; ++i) {
            gamma_ = system_.A * gamma_ + system_.B;
            phi_ = system_.A * phi_;
        }
    }
    preparedStep_ = h;
}

void HeldInputStepper::advance(const Eigen::Ref<const Eigen::VectorXd>& input) {
    if (preparedStep_ == 0.0) throw std::logic_error("HeldInputStepper: advance before prepare");
    next_.noalias() = phi_ * x_;
    next_.noalias() += gamma_ * input;
    x_.swap(next_);
}

void HeldInputStepper::output(const Eigen::Ref<const Eigen::VectorXd>& input, Eigen::Ref<Eigen::VectorXd> out) const {
    out.noalias() = system_.C * x_;
    out.noalias() += system_.D * input;
}

void HeldInputStepper::setState(const Eigen::Ref<const Eigen::VectorXd>& x) {
    if (x.size() != x_.size())
        throw std::invalid_argument("HeldInputStepper: state of size " + std::to_string(x.size()) + " for a system of " +
                                    std::to_string(x_.size()) + " states");
    x_ = x;
}

}  // namespace avcosim::lti
