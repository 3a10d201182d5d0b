// The behaviour every adaptive unit shares: it runs at the study's sample rate, one sample per
// period of a communication step (a step of k periods runs k samples with the inputs held, as an
// FMU with a fixed internal step does; a loop is meant to be stepped by one period), is open loop
// (output 0) before its enable time, and turns a failed filter into a UnitError carrying the
// filter's message, so that no NaN or runaway value leaves the unit.
#pragma once

#include "core/adaptive/divergence_guard.hpp"
#include "core/adaptive/study_sample_rate.hpp"
#include "core/adaptive/fxlms.hpp"
#include "core/adaptive/transform_domain_fxlms.hpp"
#include "fmu_controllers/adaptive_common/path_parameter.hpp"
#include "fmu_controllers/adaptive_common/shipped_path_estimates.hpp"
#include "fmi/unit.hpp"

#include <string>

namespace avcosim::controllers {

// One period at adaptive::studySampleRate (s).
inline constexpr double kSamplePeriod = 1.0 / adaptive::studySampleRate;

// The number of sample periods in communication step h: a whole number k >= 1 (to a relative
// 1e-9, the rounding of a master's grid); throws fmi::UnitError naming the unit otherwise.
int samplesInStep(double h, const std::string& unitName);

// Runs sample(t_i) for each sample t_i = t + i T of the communication step [t, t + h].
template <typename Sample>
void runSamples(double t, double h, const std::string& unitName, Sample&& sample) {
    const int samples = samplesInStep(h, unitName);
    for (int i = 0; i < samples; ++i) sample(t + i * kSamplePeriod);
}

// True once the step starting at t has reached enableTime (half a period of slack for rounding).
inline bool reachedTime(double t, double h, double time) { return t >= time - 0.5 * h; }

// Throws fmi::UnitError with the filter's message unless it is still running.
void requireRunning(adaptive::FilterStatus status, const std::string& message);

// The longest filter an adaptive unit builds, in taps: 41 s of response at 1600 Hz, where the
// study's paths decay within 4 s (6400 taps). The bound keeps a bad parameter, or one from a
// damaged FMU state, from asking for gigabytes.
inline constexpr int kMaxFilterLength = 65536;

// value as a filter length; throws fmi::UnitError naming the unit and the parameter unless
// 1 <= value <= kMaxFilterLength.
std::size_t filterLength(int value, const std::string& unitName, const char* parameterName);

// Declares the enableTime parameter (seconds; the unit outputs 0 and does not adapt before it).
void declareEnableTime(fmi::Registry& registry, double& enableTime);

// The parameters of the two FxLMS units. Defaults: Annex C1's length, and the adaptive study's
// settings for the plant whose shipped 800-tap secondary-path estimate they take: a step
// normalised by the filtered-reference power, mu = 0.002 (Annex C's unnormalised 2.5e-7 and
// 1.8e-7 belong to its unit-norm FIR models).
struct FxlmsParameters {
    int length = 500;
    double stepSize = 0.002;
    double leakage = 1.0;
    bool normalised = true;
    double regularisation = 1e-6;
    std::string secondaryPathFile = kSecondaryPath800.file;  // shipped in resources/
    double enableTime = 0.0;
    // The transform-domain modified form (TransformDomainFxLms): stepSize is then its mu in
    // (0, 2) and regularisation its floor as a fraction of the mean bin power.
    bool transformDomain = false;
    double powerWindow = 1600.0;
    std::string couplingPathFile;  // transform-domain form only; empty: reference as measured

    void declare(fmi::Registry& registry);
    // Units with a reference input only.
    void declareCouplingPath(fmi::Registry& registry);
    // Throws fmi::UnitError for a bad length (filterLength); FxLmsOptions checks the rest.
    adaptive::FxLmsOptions options(const std::string& unitName) const;
    // Throws fmi::UnitError for a bad length (filterLength); TransformDomainFxLmsOptions checks the rest.
    adaptive::TransformDomainFxLmsOptions transformDomainOptions(const std::string& unitName) const;
    // The estimate named by couplingPathFile, empty when none is named. Throws fmi::UnitError
    // when one is named for the plain form, which does not compensate the coupling.
    std::vector<double> couplingPath(const fmi::Context& context, const std::string& unitName) const;
    // The estimate named by secondaryPathFile (see loadPathParameter).
    std::vector<double> secondaryPath(const fmi::Context& context, const std::string& unitName) const;
};

// The unit facts all adaptive units share: fixed communication step (whole sample periods), FMU state
// supported, seconds declared, default experiment at the sample rate.
fmi::UnitInfo adaptiveUnitInfo(const std::string& modelIdentifier, const std::string& guid,
                               const std::string& description, double stopTime);

}  // namespace avcosim::controllers
