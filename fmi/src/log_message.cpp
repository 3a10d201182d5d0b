#include "log_message.hpp"

#include <string>

namespace avcosim::fmi {

void sendLog(const fmi2CallbackFunctions& callbacks, const char* instanceName, fmi2Status status,
             const char* category, std::string_view message) {
    if (callbacks.logger == nullptr) return;
    std::string escaped;
    escaped.reserve(message.size());
    for (const char c : message) {
        escaped += c;
        if (c == '%') escaped += '%';
    }
    callbacks.logger(callbacks.componentEnvironment, instanceName != nullptr ? instanceName : "", status, category,
                     escaped.c_str());
}

const char* categoryForStatus(fmi2Status status) {
    switch (status) {
    case fmi2Warning: return "logStatusWarning";
    case fmi2Discard: return "logStatusDiscard";
    case fmi2Error: return "logStatusError";
    case fmi2Fatal: return "logStatusFatal";
    default: return "logEvents";
    }
}

}  // namespace avcosim::fmi
