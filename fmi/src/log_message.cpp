#include "fmi/src/log_message.hpp"

namespace avcosim::fmi {

namespace {

std::string doubled(std::string_view message, char special) {
    std::string escaped;
    escaped.reserve(message.size());
    for (const char c : message) {
        escaped += c;
        if (c == special) escaped += special;
    }
    return escaped;
}

class Fmi2Sink final : public LogSink {
public:
    Fmi2Sink(const fmi2CallbackFunctions& callbacks, std::string instanceName)
        : callbacks_(callbacks), instanceName_(std::move(instanceName)) {}
    void send(Status status, const char* category, std::string_view message) const override {
        if (callbacks_.logger == nullptr) return;
        callbacks_.logger(callbacks_.componentEnvironment, instanceName_.c_str(), toFmi2(status), category,
                          doubled(message, '%').c_str());
    }

private:
    fmi2CallbackFunctions callbacks_;
    std::string instanceName_;
};

class Fmi3Sink final : public LogSink {
public:
    Fmi3Sink(fmi3LogMessageCallback logMessage, fmi3InstanceEnvironment environment)
        : logMessage_(logMessage), environment_(environment) {}
    void send(Status status, const char* category, std::string_view message) const override {
        if (logMessage_ == nullptr) return;
        logMessage_(environment_, toFmi3(status), category, doubled(message, '#').c_str());
    }

private:
    fmi3LogMessageCallback logMessage_;
    fmi3InstanceEnvironment environment_;
};

}  // namespace

std::unique_ptr<LogSink> fmi2LogSink(const fmi2CallbackFunctions& callbacks, std::string instanceName) {
    return std::make_unique<Fmi2Sink>(callbacks, std::move(instanceName));
}

std::unique_ptr<LogSink> fmi3LogSink(fmi3LogMessageCallback logMessage, fmi3InstanceEnvironment environment) {
    return std::make_unique<Fmi3Sink>(logMessage, environment);
}

const char* categoryForStatus(Status status) {
    switch (status) {
    case Status::warning: return "logStatusWarning";
    case Status::discard: return "logStatusDiscard";
    case Status::error: return "logStatusError";
    case Status::fatal: return "logStatusFatal";
    default: return "logEvents";
    }
}

}  // namespace avcosim::fmi
