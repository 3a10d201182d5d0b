#include "core/adaptive/divergence_guard.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace avcosim::adaptive {

const char* toString(FilterStatus status) {
    switch (status) {
        case FilterStatus::running: return "running";
        case FilterStatus::nonFiniteInput: return "non-finite input";
        case FilterStatus::diverged: return "diverged";
    }
    return "unknown";
}

DivergenceGuard::DivergenceGuard(std::string filterName, double bound)
    : filterName_(std::move(filterName)), bound_(bound) {
    if (!(bound > 0.0) || !std::isfinite(bound))
        throw std::invalid_argument(filterName_ + ": divergence bound must be positive and finite");
}

bool DivergenceGuard::finiteOr(FilterStatus failure, double value, const char* what) {
    if (!running()) return false;
    if (std::isfinite(value)) return true;
    std::ostringstream why;
    why << what << " is " << value;
    fail(failure, why.str());
    return false;
}

bool DivergenceGuard::acceptPositive(double value, const char* what) {
    if (!finiteOr(FilterStatus::diverged, value, what)) return false;
    if (value > 0.0) return true;
    std::ostringstream why;
    why << what << " is " << value << ", not positive (numerical breakdown)";
    fail(FilterStatus::diverged, why.str());
    return false;
}

bool DivergenceGuard::bounded(double magnitude, const char* what) {
    if (!finiteOr(FilterStatus::diverged, magnitude, what)) return false;
    if (std::abs(magnitude) <= bound_) return true;
    std::ostringstream why;
    why << what << " " << magnitude << " is beyond the bound " << bound_;
    fail(FilterStatus::diverged, why.str());
    return false;
}

void DivergenceGuard::fail(FilterStatus status, const std::string& why) {
    status_ = status;
    std::ostringstream text;
    text << filterName_ << " stopped at update " << updates_ << ": " << why;
    if (status == FilterStatus::diverged) text << " (step size too large, or an unstable loop)";
    text << "; output held at zero, adaptation stopped";
    message_ = text.str();
}

void DivergenceGuard::reset() {
    status_ = FilterStatus::running;
    message_.clear();
    updates_ = 0;
}

}  // namespace avcosim::adaptive
