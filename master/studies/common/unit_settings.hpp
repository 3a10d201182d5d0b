// The settings the studies give the packed units, typed, and their translation into the units'
// parameter bindings (start values in an SSP system). This is the only place on the master side
// that spells a unit's parameter names. Every Real crosses as %.17g text and every list of Reals
// as comma-separated %.17g, which the importer and the units read back to the same double.
//
// Where a unit runs one of core/adaptive's filters, its settings hold that filter's options, so
// that a filter the master runs itself (the FIR-model loops) and the unit get the same numbers
// from one value. An option the unit has no parameter for must keep its default: anything else
// is refused, since the unit would silently run with another value.
#pragma once

#include "core/adaptive/fxlms.hpp"
#include "core/adaptive/nlms.hpp"
#include "core/adaptive/rls.hpp"
#include "core/adaptive/transform_domain_fxlms.hpp"
#include "core/signal/multisine.hpp"
#include "master/system/system_description.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace avcosim::master {

// ThreeCartPlant. Empty or absent fields keep the structure file's or the unit's value.
struct ThreeCartPlantSettings {
    std::string structure;  // "robust_study", "adaptive_study" (shipped in resources/) or a URDF path
    std::optional<double> actuatorGain{}, actuatorPole{};  // actuator gain / (s + pole)
    std::optional<double> inputDelay{};                // s, on u
    std::optional<std::int64_t> delayBufferLength{};   // steps the delay buffer can span
    std::vector<double> cartMass{};                    // kg, cart i of the structure file (m1, m2, ...)
    std::vector<double> springStiffness{};             // N/m, spring i of the structure file (k1, k2, ...)
    std::vector<double> springDamping{};               // N s/m, damper i (b1, b2, ...)
    std::optional<double> sensorNoiseStd{};            // m/s^2, each accelerometer's white noise
    std::optional<std::int64_t> noiseSeed{};           // of that noise
};

// DisturbanceSource: white noise held over each step through gain / (s + pole)...
struct ColouredNoiseDisturbance {
    std::optional<double> noiseStd{};  // of the white noise (absent: the unit's)
    std::uint64_t seed = 1;
    double filterGain = 1.0, filterPole = 1.0;  // rad/s
};
// ...or a sum of sines.
struct MultisineDisturbance {
    signal::Multisine tones;  // N, Hz, rad
};
using DisturbanceSourceSettings = std::variant<ColouredNoiseDisturbance, MultisineDisturbance>;

// LtiController and the robust controller units (HinfController, MuController, ...), which
// share its parameters.
struct LtiControllerSettings {
    std::string controllerFile;  // state-space JSON; empty: the unit's packed design
    double enableTime = 0.0;     // s; the output is 0 before it
};

// FxlmsController (plain or transform-domain modified form).
struct FxlmsControllerSettings {
    std::variant<adaptive::FxLmsOptions, adaptive::TransformDomainFxLmsOptions> filter;
    std::string secondaryPathFile;  // FIR estimate of u -> e
    std::string couplingPathFile;   // FIR estimate of u -> x, removed from the reference; empty: none
    double enableTime = 0.0;
};

// FeedbackFxlmsController: as FxLMS with the reference rebuilt from e; no coupling path.
struct FeedbackFxlmsControllerSettings {
    std::variant<adaptive::FxLmsOptions, adaptive::TransformDomainFxLmsOptions> filter;
    std::string secondaryPathFile;
    double enableTime = 0.0;
};

// RlsFeedforwardController.
struct RlsFeedforwardControllerSettings {
    adaptive::RlsOptions filter;
    std::string secondaryPathFile;
    std::string couplingPathFile;  // empty: none
    double enableTime = 0.0;
};

// NlmsIdentifier.
struct NlmsIdentifierSettings {
    adaptive::NlmsOptions filter;
    double excitationStd = 1.0;    // of the white-noise excitation
    std::int64_t seed = 1;         // of the excitation
    std::string estimateFile;      // where the unit writes its FIR estimate at the end of the run
    std::string trueResponseFile;  // FIR reference of the misalignment output; empty: none
};

// The bindings, in a fixed order. Throw std::invalid_argument naming the option when a filter
// option the unit has no parameter for differs from its default.
std::vector<SsdParameter> parameterBindings(const ThreeCartPlantSettings& settings);
std::vector<SsdParameter> parameterBindings(const DisturbanceSourceSettings& settings);
std::vector<SsdParameter> parameterBindings(const LtiControllerSettings& settings);
std::vector<SsdParameter> parameterBindings(const FxlmsControllerSettings& settings);
std::vector<SsdParameter> parameterBindings(const FeedbackFxlmsControllerSettings& settings);
std::vector<SsdParameter> parameterBindings(const RlsFeedforwardControllerSettings& settings);
std::vector<SsdParameter> parameterBindings(const NlmsIdentifierSettings& settings);

}  // namespace avcosim::master
