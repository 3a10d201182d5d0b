#include "avcosim/fmi/call_state.hpp"

namespace avcosim::fmi {

std::string_view phaseName(Phase phase) {
    switch (phase) {
    case Phase::instantiated: return "instantiated";
    case Phase::initializationMode: return "initializationMode";
    case Phase::stepComplete: return "stepComplete";
    case Phase::stepInProgress: return "stepInProgress";
    case Phase::stepFailed: return "stepFailed";
    case Phase::stepCanceled: return "stepCanceled";
    case Phase::terminated: return "terminated";
    case Phase::error: return "error";
    case Phase::fatal: return "fatal";
    }
    return "?";
}

}  // namespace avcosim::fmi
