// What every entry point of both FMI versions does around its work: check the calling state,
// run the body, and map every exception to a status with a log message, so that nothing thrown
// by a unit crosses the C boundary (see the error policy in component.hpp).
#pragma once

#include <new>
#include <string>

#include "fmi/src/component.hpp"

namespace avcosim::fmi {

// `body()` returns the call's Status; `function` names the call in messages.
template <class Body>
Status guardedCall(Component& component, const char* function, PhaseMask allowedPhases, Body&& body) {
    if (!allowedPhases.contains(component.phase())) {
        component.logStatus(Status::error,
                            std::string(function) + " may not be called in state " + std::string(component.phaseName()));
        return Status::error;
    }
    try {
        return body();
    } catch (const CallRejected& e) {
        component.logStatus(Status::error, std::string(function) + ": " + e.what());
        return Status::error;
    } catch (const std::bad_alloc&) {
        component.enterPhase(Phase::fatal);
        component.logStatus(Status::fatal, std::string(function) + ": out of memory");
        return Status::fatal;
    } catch (const std::exception& e) {
        component.enterPhase(Phase::error);
        component.logStatus(Status::error, std::string(function) + " failed in unit '" +
                                               component.info().modelIdentifier + "': " + e.what());
        return Status::error;
    } catch (...) {
        component.enterPhase(Phase::error);
        component.logStatus(Status::error, std::string(function) + " failed in unit '" +
                                               component.info().modelIdentifier + "' with an unknown exception");
        return Status::error;
    }
}

template <class T>
void requireOut(const T* pointer, const char* what) {
    if (pointer == nullptr) throw CallRejected(std::string(what) + " is a null pointer");
}

[[noreturn]] inline void unsupported(const char* capability) {
    throw CallRejected(std::string("not supported by this FMU (") + capability + " in its modelDescription)");
}

}  // namespace avcosim::fmi
