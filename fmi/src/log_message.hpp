// Sends one message through the importer's fmi2CallbackLogger.
#pragma once

#include <string_view>

#include "avcosim/fmi/fmi2_abi.h"

namespace avcosim::fmi {

// The logger takes a printf format: '%' in the text is escaped so it reaches the user verbatim.
// Does nothing when the importer gave no logger.
void sendLog(const fmi2CallbackFunctions& callbacks, const char* instanceName, fmi2Status status,
             const char* category, std::string_view message);

// The standard's category for a message of this status.
const char* categoryForStatus(fmi2Status status);

}  // namespace avcosim::fmi
