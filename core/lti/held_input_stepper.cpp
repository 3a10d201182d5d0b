#include "core/lti/held_input_stepper.hpp"

#include <cmath>
#include <stdexcept>

namespace avcosim::lti {

long samplesPerStep(const StateSpace& system, double h) {
    if (!system.isDiscrete()) return 1;
    const double T = system.sampleTime;
    const double k = std::round(h / T);
    // Rounding of the master's grid is accepted, a fraction of a sample is not.
    if (k < 1.0 || std::abs(h - k * T) > 1e-9 * h)
        throw std::invalid_argument("communication step " + std::to_string(h) +
                                    " s is not a whole number of the discrete controller's samples (sample_time " +
                                    std::to_string(T) + " s)");
    return static_cast<long>(k);
}

HeldInputMap heldInputMap(const StateSpace& system, double h) {
    if (!(h > 0.0) || !std::isfinite(h))
        throw std::invalid_argument("communication step " + std::to_string(h) + " is not positive");
    HeldInputMap map{.step = h};
    if (!system.isDiscrete()) {
        StateSpace d = discretizeZoh(system, h);
        map.phi = std::move(d.A);
        map.gamma = std::move(d.B);
        return map;
    }
    // k samples with the input held: Phi = Ad^k, Gamma = (Ad^(k-1) + ... + I) Bd.
    const long k = samplesPerStep(system, h);
    map.phi = Eigen::MatrixXd::Identity(system.states(), system.states());
    map.gamma = Eigen::MatrixXd::Zero(system.states(), system.inputCount());
    for (long i = 0; i < k; ++i) {
        map.gamma = system.A * map.gamma + system.B;
        map.phi = system.A * map.phi;
    }
    return map;
}

HeldInputStepper::HeldInputStepper(StateSpace system)
    : HeldInputStepper(std::make_shared<const StateSpace>(std::move(system))) {}

HeldInputStepper::HeldInputStepper(std::shared_ptr<const StateSpace> system) : system_(std::move(system)) {
    if (!system_) throw std::invalid_argument("HeldInputStepper: no system");
    system_->validate();
    for (const auto* m : {&system_->A, &system_->B, &system_->C, &system_->D})
        if (!m->allFinite()) throw std::invalid_argument("HeldInputStepper: the system holds NaN or Inf");
    x_ = Eigen::VectorXd::Zero(system_->states());
    next_ = x_;
}

bool HeldInputMap::isFor(double h) const { return std::abs(h - step) <= 1e-12 * h; }

bool HeldInputStepper::isPreparedFor(double h) const { return map_ && map_->isFor(h); }

void HeldInputStepper::prepare(double h) {
    if (isPreparedFor(h)) return;
    map_ = std::make_shared<const HeldInputMap>(heldInputMap(*system_, h));
}

void HeldInputStepper::prepare(std::shared_ptr<const HeldInputMap> map) {
    if (!map || map->phi.rows() != system_->states() || map->phi.cols() != system_->states() ||
        map->gamma.rows() != system_->states() || map->gamma.cols() != system_->inputCount())
        throw std::invalid_argument("HeldInputStepper: the map does not fit the system");
    map_ = std::move(map);
}

void HeldInputStepper::advance(const Eigen::Ref<const Eigen::VectorXd>& input) {
    if (!map_) throw std::logic_error("HeldInputStepper: advance before prepare");
    next_.noalias() = map_->phi * x_;
    next_.noalias() += map_->gamma * input;
    x_.swap(next_);
}

void HeldInputStepper::output(const Eigen::Ref<const Eigen::VectorXd>& input, Eigen::Ref<Eigen::VectorXd> out) const {
    out.noalias() = system_->C * x_;
    out.noalias() += system_->D * input;
}

void HeldInputStepper::setState(const Eigen::Ref<const Eigen::VectorXd>& x) {
    if (x.size() != x_.size())
        throw std::invalid_argument("HeldInputStepper: state of size " + std::to_string(x.size()) + " for a system of " +
                                    std::to_string(x_.size()) + " states");
    x_ = x;
}

}  // namespace avcosim::lti
