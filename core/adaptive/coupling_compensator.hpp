// Feedforward compensation of the feedback coupling: the actuator also shakes the reference
// sensor, through the coupling path F. Subtracting the contribution F_hat u of the controls
// already sent gives back the reference the disturbance alone would have produced, so the
// feedforward filter does not close an unintended loop through F.
#pragma once

#include "core/adaptive/path_contribution.hpp"

#include <vector>

namespace avcosim::adaptive {

class CouplingCompensator {
public:
    // Throws std::invalid_argument for an empty or non-finite coupling estimate.
    explicit CouplingCompensator(std::vector<double> couplingPathEstimate)
        : coupling_(std::move(couplingPathEstimate), "feedback-coupling estimate") {}

    // The measured reference with the predicted coupling removed.
    double compensate(double measuredReference) const { return measuredReference - coupling_.predicted(); }
    // Call once per sample with the control just sent.
    void record(double control) { coupling_.record(control); }
    void reset() { coupling_.reset(); }
    PathContribution& couplingPath() { return coupling_; }
    const PathContribution& couplingPath() const { return coupling_; }

private:
    PathContribution coupling_;
};

}  // namespace avcosim::adaptive
