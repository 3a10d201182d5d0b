// Runs a state-space system over communication steps with its input held constant in each:
// the exact map x(t + h) = Phi x(t) + Gamma u(t), computed once per step size.
#pragma once

#include "core/lti/state_space.hpp"

namespace avcosim::lti {

class HeldInputStepper {
public:
    // A continuous system is discretised exactly (zero-order hold over h); a discrete one with
    // period T accepts steps h = k T (k >= 1 whole samples, input held over all of them).
    explicit HeldInputStepper(StateSpace system);

    // Prepares Phi and Gamma for step h; nothing to do when h is the step already prepared (to a
    // relative 1e-12, so grid rounding does not redo the matrix exponential). Throws
    // std::invalid_argument when h does not suit a discrete system or is not positive.
    void prepare(double h);
    // x <- Phi x + Gamma u, for the step last prepared. Allocates nothing.
    void advance(const Eigen::Ref<const Eigen::VectorXd>& input);
    // y = C x + D u. Allocates nothing.
    void output(const Eigen::Ref<const Eigen::VectorXd>& input, Eigen::Ref<Eigen::VectorXd> out) const;

    const StateSpace& system() const { return system_; }
    const Eigen::VectorXd& state() const { return x_; }
    void setState(const Eigen::Ref<const Eigen::VectorXd>& x);
    // The number of samples a discrete step of h covers (1 for continuous systems).
    long samplesPerStep(double h) const;

private:
    StateSpace system_;
    Eigen::MatrixXd phi_, gamma_;
    Eigen::VectorXd x_, next_;
    double preparedStep_ = 0.0;
};

}  // namespace avcosim::lti
