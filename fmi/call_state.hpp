// The Co-Simulation state machines of FMI 2.0 (§4.2.4) and FMI 3.0 (§2.3, §4.2): the states an
// instance can be in and, for every function, the mask of states in which a call is allowed.
// One set of states serves both versions; FMI 3.0 names them differently (Step Mode is
// stepComplete) and never enters the FMI 2.0-only ones.
#pragma once

#include <cstdint>
#include <string_view>

namespace avcosim::fmi {

enum class FmiVersion : std::uint8_t { fmi2, fmi3 };

enum class Phase : std::uint16_t {
    instantiated = 1u << 0,
    initializationMode = 1u << 1,
    stepComplete = 1u << 2,    // FMI 3.0: Step Mode
    stepInProgress = 1u << 3,  // never entered: steps are synchronous
    stepFailed = 1u << 4,      // FMI 2.0 only: after fmi2DoStep returned fmi2Discard
    stepCanceled = 1u << 5,    // never entered: there is nothing to cancel
    terminated = 1u << 6,
    error = 1u << 7,  // the unit failed (FMI 3.0 calls it Terminated): values may still be read
    fatal = 1u << 8,
};

// The state's name as the version's standard writes it, for messages.
std::string_view phaseName(Phase phase, FmiVersion version = FmiVersion::fmi2);

// A set of phases, built with |.
struct PhaseMask {
    std::uint16_t bits = 0;
    constexpr bool contains(Phase p) const { return (bits & static_cast<std::uint16_t>(p)) != 0; }
};
constexpr PhaseMask operator|(Phase a, Phase b) {
    return {static_cast<std::uint16_t>(static_cast<std::uint16_t>(a) | static_cast<std::uint16_t>(b))};
}
constexpr PhaseMask operator|(PhaseMask a, Phase b) {
    return {static_cast<std::uint16_t>(a.bits | static_cast<std::uint16_t>(b))};
}

// Allowed states per fmi2* function, from the FMI 2.0 table for Co-Simulation.
namespace allowed {
using enum Phase;
inline constexpr PhaseMask anyLiving = instantiated | initializationMode | stepComplete | stepInProgress |
                                       stepFailed | stepCanceled | terminated | error;
inline constexpr PhaseMask setDebugLogging = anyLiving;
inline constexpr PhaseMask freeInstance = anyLiving | fatal;  // freeing must always be possible
inline constexpr PhaseMask setupExperiment = PhaseMask{} | instantiated;
inline constexpr PhaseMask enterInitializationMode = PhaseMask{} | instantiated;
inline constexpr PhaseMask exitInitializationMode = PhaseMask{} | initializationMode;
inline constexpr PhaseMask terminate = stepComplete | stepFailed | stepCanceled;
inline constexpr PhaseMask reset = anyLiving;
inline constexpr PhaseMask getValues =
    initializationMode | stepComplete | stepFailed | stepCanceled | terminated | error;
inline constexpr PhaseMask setValues = instantiated | initializationMode | stepComplete;
inline constexpr PhaseMask fmuState = anyLiving;
inline constexpr PhaseMask directionalDerivative = getValues;
inline constexpr PhaseMask setRealInputDerivatives = setValues;
inline constexpr PhaseMask getRealOutputDerivatives = stepComplete | stepFailed | stepCanceled | terminated | error;
inline constexpr PhaseMask doStep = PhaseMask{} | stepComplete;
inline constexpr PhaseMask cancelStep = PhaseMask{} | stepInProgress;
inline constexpr PhaseMask getStatus = stepComplete | stepInProgress | stepFailed | terminated;
}  // namespace allowed

// Allowed states per fmi3* function for a Co-Simulation FMU without Event Mode, clocks or
// structural parameters (FMI 3.0 §2.3, §4.2.1). Functions of Event Mode, Configuration Mode,
// Model Exchange and Scheduled Execution are allowed in no state an instance of it can reach.
namespace allowed3 {
using enum Phase;
inline constexpr PhaseMask anyLiving = instantiated | initializationMode | stepComplete | terminated | error;
inline constexpr PhaseMask setDebugLogging = anyLiving;
inline constexpr PhaseMask freeInstance = anyLiving | fatal;
inline constexpr PhaseMask enterInitializationMode = PhaseMask{} | instantiated;
inline constexpr PhaseMask exitInitializationMode = PhaseMask{} | initializationMode;
inline constexpr PhaseMask terminate = PhaseMask{} | stepComplete;
inline constexpr PhaseMask reset = anyLiving;
// Start values may be read before initialization (§2.3.2, "Get variable start values").
inline constexpr PhaseMask getValues = instantiated | initializationMode | stepComplete | terminated | error;
inline constexpr PhaseMask setValues = instantiated | initializationMode | stepComplete;
inline constexpr PhaseMask fmuState = anyLiving;
inline constexpr PhaseMask doStep = PhaseMask{} | stepComplete;
}  // namespace allowed3

}  // namespace avcosim::fmi
