// Normalised LMS: an adaptive FIR w that makes w . x(n) follow a desired signal d(n), with
// the regularised step mu / (eps + ||x(n)||^2) so that the convergence speed does not depend
// on the input power and a silent input does not divide by zero.
#pragma once

#include "core/adaptive/divergence_guard.hpp"
#include "core/adaptive/tapped_delay_line.hpp"

#include <cstddef>
#include <span>
#include <vector>

namespace avcosim::adaptive {

struct NlmsOptions {
    std::size_t length = 0;
    double stepSize = 0.5;          // mu; stable for 0 < mu < 2
    double regularisation = 1e-6;   // eps, in the units of ||x||^2
    double divergenceBound = 1e12;  // on |output| and ||w||
};

class Nlms {
public:
    // Throws std::invalid_argument for a zero length, a non-positive step or a negative eps.
    explicit Nlms(const NlmsOptions& options);

    // One sample: pushes input, returns the a priori error d - w . x, then updates w.
    // Once the filter has failed it returns 0 and leaves w as it was (see status()).
    double adapt(double input, double desired);

    double output() const { return output_; }  // w . x of the last update (a priori)
    std::span<const double> weights() const { return weights_; }
    std::size_t length() const { return weights_.size(); }
    FilterStatus status() const { return guard_.status(); }
    const std::string& message() const { return guard_.message(); }
    // Weights to zero, empty delay line, status running again.
    void reset();

    // For restoring a saved filter exactly; sizes must match (std::invalid_argument otherwise).
    TappedDelayLine& delayLine() { return line_; }
    const TappedDelayLine& delayLine() const { return line_; }
    void setWeights(std::span<const double> weights);

private:
    NlmsOptions options_;
    TappedDelayLine line_;
    std::vector<double> weights_;
    double output_ = 0.0;
    DivergenceGuard guard_;
};

}  // namespace avcosim::adaptive
