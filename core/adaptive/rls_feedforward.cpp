#include "adaptive/rls_feedforward.hpp"

#include "adaptive/vector_ops.hpp"

namespace avcosim::adaptive {

RlsFeedforward::RlsFeedforward(const RlsOptions& options, const std::vector<double>& secondaryPathEstimate,
                               std::vector<double> couplingPathEstimate)
    : rls_(options),
      regressors_(options.order, secondaryPathEstimate),
      secondaryPath_(secondaryPathEstimate, "secondary-path estimate"),
      guard_("RLS feedforward", options.divergenceBound) {
    if (!couplingPathEstimate.empty()) coupling_.emplace(std::move(couplingPathEstimate));
}

double RlsFeedforward::step(double measuredReference, double error) {
    if (!guard_.acceptInput(error, "error") || !guard_.acceptInput(measuredReference, "reference"))
        return 0.0;
    guard_.countUpdate();
    compensated_ = coupling_ ? coupling_->compensate(measuredReference) : measuredReference;
    regressors_.push(compensated_);
    const double disturbance = error - secondaryPath_.predicted();
    rls_.update(regressors_.filtered(), -disturbance);
    double control = 0.0;
    if (rls_.status() == FilterStatus::running) {
        control = dot(rls_.weights(), regressors_.reference());
        if (!guard_.acceptOutput(control)) control = 0.0;
    }
    secondaryPath_.record(control);
    if (coupling_) coupling_->record(control);
    return control;
}

FilterStatus RlsFeedforward::status() const {
    return guard_.running() ? rls_.status() : guard_.status();
}

const std::string& RlsFeedforward::message() const {
    return guard_.running() ? rls_.message() : guard_.message();
}

void RlsFeedforward::reset() {
    rls_.reset();
    regressors_.reset();
    secondaryPath_.reset();
    if (coupling_) coupling_->reset();
    guard_.reset();
    compensated_ = 0.0;
}

}  // namespace avcosim::adaptive
