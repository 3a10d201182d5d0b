#include "core/adaptive/rls_feedforward.hpp"

#include "core/adaptive/vector_ops.hpp"

namespace avcosim::adaptive {

namespace {
std::variant<Rls, FastRls> makeFilter(const RlsOptions& options, RlsAlgorithm algorithm) {
    if (algorithm == RlsAlgorithm::fast) return std::variant<Rls, FastRls>(std::in_place_type<FastRls>, options);
    return std::variant<Rls, FastRls>(std::in_place_type<Rls>, options);
}
}  // namespace

RlsFeedforward::RlsFeedforward(const RlsOptions& options, const std::vector<double>& secondaryPathEstimate,
                               std::vector<double> couplingPathEstimate, RlsAlgorithm algorithm)
    : rls_(makeFilter(options, algorithm)),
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
    if (Rls* squareRoot = squareRootFilter()) squareRoot->update(regressors_.filtered(), -disturbance);
    else fastFilter()->update(regressors_.filtered()[0], -disturbance);
    double control = 0.0;
    if (filterStatus() == FilterStatus::running) {
        control = dot(weights(), regressors_.reference());
        if (!guard_.acceptOutput(control)) control = 0.0;
    }
    secondaryPath_.record(control);
    if (coupling_) coupling_->record(control);
    return control;
}

std::span<const double> RlsFeedforward::weights() const {
    return std::visit([](const auto& filter) { return filter.weights(); }, rls_);
}

FilterStatus RlsFeedforward::filterStatus() const {
    return std::visit([](const auto& filter) { return filter.status(); }, rls_);
}

void RlsFeedforward::observe(double measuredReference) {
    if (!guard_.acceptInput(measuredReference, "reference")) return;
    compensated_ = coupling_ ? coupling_->compensate(measuredReference) : measuredReference;
    regressors_.push(compensated_);
    if (FastRls* fast = fastFilter()) fast->observe(regressors_.filtered()[0]);
    secondaryPath_.record(0.0);
    if (coupling_) coupling_->record(0.0);
}

FilterStatus RlsFeedforward::status() const { return guard_.running() ? filterStatus() : guard_.status(); }

const std::string& RlsFeedforward::message() const {
    return guard_.running() ? std::visit([](const auto& filter) -> const std::string& { return filter.message(); }, rls_)
                            : guard_.message();
}

void RlsFeedforward::reset() {
    std::visit([](auto& filter) { filter.reset(); }, rls_);
    regressors_.reset();
    secondaryPath_.reset();
    if (coupling_) coupling_->reset();
    guard_.reset();
    compensated_ = 0.0;
}

}  // namespace avcosim::adaptive
