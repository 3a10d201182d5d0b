// Runs a state-space system over communication steps with its input held constant in each:
// the exact map x(t + h) = Phi x(t) + Gamma u(t), computed once per step size. The system and
// the map are immutable and may be shared between steppers (instances of one controller).
#pragma once

#include "core/lti/state_space.hpp"

#include <memory>

namespace avcosim::lti {

// The exact map of one step size h.
struct HeldInputMap {
    double step = 0.0;
    Eigen::MatrixXd phi, gamma;
    // Whether it is the map of h (to a relative 1e-12, so that grid rounding does not redo the
    // matrix exponential).
    bool isFor(double h) const;
};

// A continuous system is discretised exactly (zero-order hold over h); a discrete one with
// period T accepts steps h = k T (k >= 1 whole samples, input held over all of them). Throws
// std::invalid_argument when h is not positive and finite or does not suit a discrete system.
HeldInputMap heldInputMap(const StateSpace& system, double h);

// The number of samples a discrete step of h covers (1 for continuous systems); throws
// std::invalid_argument when h is not a whole number of samples.
long samplesPerStep(const StateSpace& system, double h);

class HeldInputStepper {
public:
    // Throws std::invalid_argument when the system is inconsistent or holds NaN or Inf.
    explicit HeldInputStepper(StateSpace system);
    explicit HeldInputStepper(std::shared_ptr<const StateSpace> system);

    // Whether the map prepared last is that of h (HeldInputMap::isFor).
    bool isPreparedFor(double h) const;
    // Prepares the map of step h, unless it is prepared already. Throws as heldInputMap.
    void prepare(double h);
    // Prepares a map computed elsewhere by heldInputMap for this stepper's system.
    void prepare(std::shared_ptr<const HeldInputMap> map);
    // x <- Phi x + Gamma u, for the step last prepared. Allocates nothing.
    void advance(const Eigen::Ref<const Eigen::VectorXd>& input);
    // y = C x + D u. Allocates nothing.
    void output(const Eigen::Ref<const Eigen::VectorXd>& input, Eigen::Ref<Eigen::VectorXd> out) const;

    const StateSpace& system() const { return *system_; }
    const std::shared_ptr<const StateSpace>& sharedSystem() const { return system_; }
    const Eigen::VectorXd& state() const { return x_; }
    void setState(const Eigen::Ref<const Eigen::VectorXd>& x);

private:
    std::shared_ptr<const StateSpace> system_;
    std::shared_ptr<const HeldInputMap> map_;
    Eigen::VectorXd x_, next_;
};

}  // namespace avcosim::lti
