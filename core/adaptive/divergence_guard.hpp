// Watches an adaptive filter's output and weights: once either is non-finite or beyond a bound
// the filter is marked as failed with a message saying why, and it stops adapting and outputs
// zero until reset, so that no NaN or runaway value ever leaves it.
#pragma once

#include <string>

namespace avcosim::adaptive {

enum class FilterStatus {
    running,         // adapting normally
    nonFiniteInput,  // an input sample was NaN or infinite
    diverged,        // output or weights non-finite or beyond the bound
};

const char* toString(FilterStatus status);

class DivergenceGuard {
public:
    // filterName prefixes every message; bound limits |output| and the weight norm.
    // Throws std::invalid_argument unless bound is positive and finite.
    DivergenceGuard(std::string filterName, double bound);

    bool running() const { return status_ == FilterStatus::running; }
    FilterStatus status() const { return status_; }
    // Empty while running; otherwise what failed, at which update, with the offending value.
    const std::string& message() const { return message_; }
    double bound() const { return bound_; }

    // Each returns true while the filter may go on. The message is built only on failure.
    bool acceptInput(double value, const char* what) {
        return finiteOr(FilterStatus::nonFiniteInput, value, what);
    }
    bool acceptOutput(double output) { return bounded(output, "output"); }
    bool acceptWeights(double weightNorm) { return bounded(weightNorm, "weight norm"); }
    // Any internal quantity that must stay finite (`what` names it in the message).
    bool acceptFinite(double value, const char* what) {
        return finiteOr(FilterStatus::diverged, value, what);
    }
    // An internal quantity that is positive in exact arithmetic (an energy, a conversion factor):
    // zero, negative or non-finite marks a numerical breakdown.
    bool acceptPositive(double value, const char* what);
    // Counts updates so that a failure says when it happened.
    void countUpdate() { ++updates_; }
    void reset();

private:
    bool finiteOr(FilterStatus failure, double value, const char* what);
    bool bounded(double magnitude, const char* what);
    void fail(FilterStatus status, const std::string& why);

    std::string filterName_;
    double bound_;
    FilterStatus status_ = FilterStatus::running;
    std::string message_;
    long long updates_ = 0;
};

}  // namespace avcosim::adaptive
