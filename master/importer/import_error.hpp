// Errors of the importer: ImportError for a bad FMU file or description, FmiCallError for an
// fmi2* call that did not return fmi2OK/fmi2Warning.
#pragma once

#include <stdexcept>
#include <string>

#include "fmi/fmi2_abi.h"

namespace avcosim::importer {

struct ImportError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct FmiCallError : std::runtime_error {
    FmiCallError(const std::string& message, fmi2Status returned) : std::runtime_error(message), status(returned) {}
    fmi2Status status;  // what the call returned: fmi2Discard, fmi2Error, fmi2Fatal (or fmi2Pending)
};

}  // namespace avcosim::importer
