// The FMI 2.0 Co-Simulation state machine (standard §4.2.4): the states an instance can be in
// and, for every fmi2* function, the mask of states in which a call is allowed.
#pragma once

#include <cstdint>
#include <string_view>

namespace avcosim::fmi {

enum class Phase : std::uint16_t {
    instantiated = 1u << 0,
    initializationMode = 1u << 1,
    stepComplete = 1u << 2,
    stepInProgress = 1u << 3,  // never entered: steps are synchronous
    stepFailed = 1u << 4,      // after fmi2DoStep returned fmi2Discard
    stepCanceled = 1u << 5,    // never entered: there is nothing to cancel
    terminated = 1u << 6,
    error = 1u << 7,
    fatal = 1u << 8,
};

std::string_view phaseName(Phase phase);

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

// Allowed states per function, from the standard's table for Co-Simulation.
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

}  // namespace avcosim::fmi
