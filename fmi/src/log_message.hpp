// How messages reach the importer: a status shared by both FMI versions and one sink per
// version's logger callback, each escaping what its standard gives a meaning to.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "fmi/fmi2_abi.h"
#include "fmi/fmi3_abi.h"

namespace avcosim::fmi {

// Numbered as fmi2Status and fmi3Status are (OK 0 .. Fatal 4), so either converts by value.
enum class Status : int { ok = 0, warning = 1, discard = 2, error = 3, fatal = 4 };

inline fmi2Status toFmi2(Status s) { return static_cast<fmi2Status>(s); }
inline fmi3Status toFmi3(Status s) { return static_cast<fmi3Status>(s); }

class LogSink {
public:
    virtual ~LogSink() = default;
    // Delivers one message as it is meant to be read. Does nothing when the importer gave no logger.
    virtual void send(Status status, const char* category, std::string_view message) const = 0;
};

// fmi2CallbackLogger takes a printf format: '%' is escaped so that the text arrives verbatim.
// The callbacks are copied; instanceName is kept.
std::unique_ptr<LogSink> fmi2LogSink(const fmi2CallbackFunctions& callbacks, std::string instanceName);

// fmi3LogMessageCallback reads "#<vr>#" as a variable reference: '#' is doubled (§2.3.1).
std::unique_ptr<LogSink> fmi3LogSink(fmi3LogMessageCallback logMessage, fmi3InstanceEnvironment environment);

// The standard's category for a message of this status (the same names in both versions).
const char* categoryForStatus(Status status);

}  // namespace avcosim::fmi
