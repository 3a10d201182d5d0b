#include "fmi/call_state.hpp"

namespace avcosim::fmi {

std::string_view phaseName(Phase phase, FmiVersion version) {
    const bool fmi3 = version == FmiVersion::fmi3;
    switch (phase) {
    case Phase::instantiated: return fmi3 ? "Instantiated" : "instantiated";
    case Phase::initializationMode: return fmi3 ? "Initialization Mode" : "initializationMode";
    case Phase::stepComplete: return fmi3 ? "Step Mode" : "stepComplete";
    case Phase::stepInProgress: return "stepInProgress";
    case Phase::stepFailed: return "stepFailed";
    case Phase::stepCanceled: return "stepCanceled";
    case Phase::terminated: return fmi3 ? "Terminated" : "terminated";
    case Phase::error: return fmi3 ? "Terminated (after an error)" : "error";
    case Phase::fatal: return "fatal";
    }
    return "?";
}

}  // namespace avcosim::fmi
