// The three controllers of the adaptive study with their disturbances (Annex C) and the
// settings chosen for this plant, one object that steps whichever core filter a case uses, and
// the case's controller unit: the FIR-model loop, the co-simulated unit and the final comparison
// run the same algorithm with the same options (one value of the core filter's options each).
#pragma once

#include "core/adaptive/feedback_fxlms.hpp"
#include "core/adaptive/feedback_transform_domain_fxlms.hpp"
#include "core/adaptive/fxlms.hpp"
#include "core/adaptive/rls_feedforward.hpp"
#include "core/adaptive/transform_domain_fxlms.hpp"
#include "core/signal/multisine.hpp"
#include "master/system/system_description.hpp"

#include <string>
#include <variant>
#include <vector>

namespace avcosim::master {

enum class ControllerKind { fxlms, feedbackFxlms, rls };

struct ControlCase {
    std::string key;    // "fxlms", "feedback_fxlms", "rls", ... (metrics.json keys)
    std::string title;
    ControllerKind kind;
    signal::Multisine disturbance;  // force d on cart 1 (N), the colouring 8/(s + 10) included
    std::vector<double> toneFrequencies;  // Hz, for the per-tone convergence times
    std::size_t length = 0;         // taps of the control filter (features of the transform form)
    double stepSize = 0.0;          // FxLMS kinds: normalised step mu
    bool transformDomain = false;   // FxLMS kinds: TransformDomainFxLms instead of FxLms
    double initialInverseCovariance = 0.0;  // RLS: p0
    double forgettingFactor = 1.0;          // RLS: lambda
    bool compensateCoupling = false;        // feedforward: remove F_hat u from the reference
    double studyAttenuationDb = 0.0;        // the study's figure for this structure
};

// The steady state of the multisine m after gain/(s + pole): each tone scaled by
// gain / |j w + pole| and delayed by atan(w / pole). Exact once the filter's own transient
// (time constant 1 / pole = 0.1 s) has died out, long before any window the study measures.
signal::Multisine coloured(const signal::Multisine& m, double gain, double pole);

// FxLMS: 24 harmonics of 5 Hz, unit amplitudes, random phases; feedback FxLMS and RLS: six sines
// at 10, 15, 20, 30, 50, 60 Hz with Annex C2 and C3 amplitudes; all through the colouring Wdist
// (study_systems.hpp: part of the identified primary path the study's Annex C drives). Each
// FxLMS structure as the study ran it (plain, normalised step) and in the transform-domain
// modified form. Phases drawn from `seed`.
std::vector<ControlCase> controlCases(std::uint64_t seed);

// The path estimates a controller is given (FIR taps at 1600 Hz, h[0] first).
struct PathEstimates {
    std::vector<double> secondary;  // u -> am2
    std::vector<double> coupling;   // u -> am1 (RLS with compensation only)
};

// The case's core filter, stepped with (reference, residual) each sample.
class CoreController {
public:
    CoreController(const ControlCase& c, const PathEstimates& estimates);
    // Returns u(n); the feedback kind ignores the reference.
    double step(double reference, double error);
    // While open: the transform-domain forms and the RLS take their input in (as their units do);
    // no-op otherwise.
    void observe(double reference, double error);
    adaptive::FilterStatus status() const;
    const std::string& message() const;

private:
    std::variant<adaptive::FxLms, adaptive::FeedbackFxLms, adaptive::TransformDomainFxLms,
                 adaptive::FeedbackTransformDomainFxLms, adaptive::RlsFeedforward>
        filter_;
};

// The controller unit of the case and its parameter bindings (file parameters as given).
struct ControllerUnit {
    std::string modelIdentifier;
    std::vector<SsdParameter> parameters;
    bool takesReference;  // has an input x
};
ControllerUnit controllerUnit(const ControlCase& c, const std::string& secondaryFile,
                              const std::string& couplingFile, double enableTime);

}  // namespace avcosim::master
