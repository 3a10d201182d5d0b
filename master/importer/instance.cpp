#include "instance.hpp"

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <charconv>
#include <cstdarg>
#include <cstdio>
#include <iostream>
#include <utility>

namespace avcosim::importer {

struct Instance::LogSink {
    std::string instanceName;
    std::vector<std::string> lines;
    fmi2CallbackFunctions callbacks{};

    void add(std::string line) {
        if (lines.size() == maxMessages) lines.erase(lines.begin());
        lines.push_back(std::move(line));
    }
};

namespace {

const char* statusName(fmi2Status s) {
    switch (s) {
    case fmi2OK: return "OK";
    case fmi2Warning: return "Warning";
    case fmi2Discard: return "Discard";
    case fmi2Error: return "Error";
    case fmi2Fatal: return "Fatal";
    case fmi2Pending: return "Pending";
    }
    return "?";
}

void collectLog(fmi2ComponentEnvironment environment, fmi2String, fmi2Status status, fmi2String category,
                fmi2String message, ...) {
    auto* sink = static_cast<Instance::LogSink*>(environment);
    char text[4096];
    va_list args;
    va_start(args, message);
    std::vsnprintf(text, sizeof text, message != nullptr ? message : "", args);
    va_end(args);
    sink->add(std::string("[") + statusName(status) + "] [" + (category != nullptr ? category : "") + "] " + text);
}

template <class T>
void requireSameSize(std::span<const unsigned> vrs, std::span<T> values, const char* function) {
    if (vrs.size() != values.size())
        throw std::invalid_argument(std::string(function) + ": " + std::to_string(vrs.size()) + " value references but " +
                                    std::to_string(values.size()) + " values");
}

template <class T>
T parseNumber(const std::string& text, const std::string& name) {
    T value{};
    const auto r = std::from_chars(text.data(), text.data() + text.size(), value);
    if (r.ec != std::errc{} || r.ptr != text.data() + text.size())
        throw ImportError("value '" + text + "' for '" + name + "' is not a valid number of its type");
    return value;
}

// An enumeration value by item name ("down") or by number ("2").
int enumerationValue(const ModelDescription& md, const ModelVariable& v, const std::string& text) {
    const SimpleType* type = md.findType(v.declaredType);
    std::string names;
    for (const auto& item : type != nullptr ? type->items : std::vector<EnumerationItem>{}) {
        if (item.name == text) return item.value;
        names += (names.empty() ? "" : ", ") + item.name;
    }
    if (text.empty() || !(std::isdigit(static_cast<unsigned char>(text.front())) || text.front() == '-'))
        throw ImportError("value '" + text + "' for enumeration '" + v.name + "' is not one of its items (" + names +
                          ") nor a number");
    return parseNumber<int>(text, v.name);
}

}  // namespace

Instance::Instance(std::shared_ptr<Fmu> fmu, std::string instanceName, bool debugLogging)
    : fmu_(std::move(fmu)), sink_(std::make_unique<LogSink>()) {
    sink_->instanceName = std::move(instanceName);
    // Memory callbacks are mandatory in FMI 2.0: FMUs that do not declare
    // canNotUseMemoryManagementFunctions allocate through them (and may refuse to instantiate without).
    sink_->callbacks = {collectLog, std::calloc, std::free, nullptr, sink_.get()};
    const ModelDescription& md = fmu_->description();
    time_ = md.startTime.value_or(0.0);
    component_ = fmu_->functions().instantiate(sink_->instanceName.c_str(), fmi2CoSimulation, md.guid.c_str(),
                                               fmu_->resourceUri().c_str(), &sink_->callbacks, fmi2False,
                                               debugLogging ? fmi2True : fmi2False);
    if (component_ == nullptr) {
        std::string why;
        for (const auto& line : sink_->lines) why += "\n  " + line;
        throw FmiCallError("instance '" + sink_->instanceName + "' of " + fmu_->file().string() +
                               ": fmi2Instantiate returned null" + why,
                           fmi2Error);
    }
}

Instance::~Instance() {
    if (component_ != nullptr) fmu_->functions().freeInstance(component_);
}

Instance::Instance(Instance&& other) noexcept
    : fmu_(std::move(other.fmu_)),
      sink_(std::move(other.sink_)),
      component_(std::exchange(other.component_, nullptr)),
      time_(other.time_),
      booleans_(std::move(other.booleans_)) {}

Instance& Instance::operator=(Instance&& other) noexcept {
    if (this != &other) {
        if (component_ != nullptr) fmu_->functions().freeInstance(component_);
        fmu_ = std::move(other.fmu_);
        sink_ = std::move(other.sink_);
        component_ = std::exchange(other.component_, nullptr);
        time_ = other.time_;
        booleans_ = std::move(other.booleans_);
    }
    return *this;
}

const std::string& Instance::name() const { return sink_->instanceName; }
const std::vector<std::string>& Instance::messages() const { return sink_->lines; }

void Instance::check(fmi2Status status, const char* function) {
    if (status == fmi2OK) return;
    if (status == fmi2Warning) {
        const std::string line = "instance '" + name() + "': " + function + " returned fmi2Warning at t=" + std::to_string(time_);
        std::clog << line << "\n";
        sink_->add(line);
        return;
    }
    std::string text = "instance '" + name() + "' (" + fmu_->description().modelIdentifier + "): " + function +
                       " returned fmi2" + statusName(status) + " at t=" + std::to_string(time_);
    const auto& lines = sink_->lines;
    const std::size_t shown = std::min<std::size_t>(lines.size(), 8);
    if (shown > 0) text += "; last messages:";
    for (std::size_t i = lines.size() - shown; i < lines.size(); ++i) text += "\n  " + lines[i];
    throw FmiCallError(text, status);
}

void Instance::setDebugLogging(bool loggingOn, const std::vector<std::string>& categories) {
    std::vector<fmi2String> names;
    for (const auto& c : categories) names.push_back(c.c_str());
    check(fmu_->functions().setDebugLogging(component_, loggingOn ? fmi2True : fmi2False, names.size(), names.data()),
          "fmi2SetDebugLogging");
}

void Instance::setupExperiment(double start, std::optional<double> stop, std::optional<double> tolerance) {
    check(fmu_->functions().setupExperiment(component_, tolerance ? fmi2True : fmi2False, tolerance.value_or(0.0), start,
                                            stop ? fmi2True : fmi2False, stop.value_or(0.0)),
          "fmi2SetupExperiment");
    time_ = start;
}

void Instance::enterInitializationMode() {
    check(fmu_->functions().enterInitializationMode(component_), "fmi2EnterInitializationMode");
}
void Instance::exitInitializationMode() {
    check(fmu_->functions().exitInitializationMode(component_), "fmi2ExitInitializationMode");
}

void Instance::setReal(std::span<const unsigned> vrs, std::span<const double> values) {
    requireSameSize(vrs, values, "setReal");
    check(fmu_->functions().setReal(component_, vrs.data(), vrs.size(), values.data()), "fmi2SetReal");
}
void Instance::getReal(std::span<const unsigned> vrs, std::span<double> values) {
    requireSameSize(vrs, values, "getReal");
    check(fmu_->functions().getReal(component_, vrs.data(), vrs.size(), values.data()), "fmi2GetReal");
}
void Instance::setInteger(std::span<const unsigned> vrs, std::span<const int> values) {
    requireSameSize(vrs, values, "setInteger");
    check(fmu_->functions().setInteger(component_, vrs.data(), vrs.size(), values.data()), "fmi2SetInteger");
}
void Instance::getInteger(std::span<const unsigned> vrs, std::span<int> values) {
    requireSameSize(vrs, values, "getInteger");
    check(fmu_->functions().getInteger(component_, vrs.data(), vrs.size(), values.data()), "fmi2GetInteger");
}

std::vector<int>& Instance::booleanBuffer(std::size_t n) {
    booleans_.resize(n);
    return booleans_;
}

void Instance::setBoolean(std::span<const unsigned> vrs, std::span<const bool> values) {
    requireSameSize(vrs, values, "setBoolean");
    auto& buffer = booleanBuffer(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) buffer[i] = values[i] ? fmi2True : fmi2False;
    check(fmu_->functions().setBoolean(component_, vrs.data(), vrs.size(), buffer.data()), "fmi2SetBoolean");
}
void Instance::getBoolean(std::span<const unsigned> vrs, std::span<bool> values) {
    requireSameSize(vrs, values, "getBoolean");
    auto& buffer = booleanBuffer(values.size());
    check(fmu_->functions().getBoolean(component_, vrs.data(), vrs.size(), buffer.data()), "fmi2GetBoolean");
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = buffer[i] != fmi2False;
}

void Instance::setString(std::span<const unsigned> vrs, std::span<const std::string> values) {
    requireSameSize(vrs, values, "setString");
    std::vector<fmi2String> pointers;
    for (const auto& v : values) pointers.push_back(v.c_str());
    check(fmu_->functions().setString(component_, vrs.data(), vrs.size(), pointers.data()), "fmi2SetString");
}
void Instance::getString(std::span<const unsigned> vrs, std::span<std::string> values) {
    requireSameSize(vrs, values, "getString");
    std::vector<fmi2String> pointers(vrs.size(), nullptr);
    check(fmu_->functions().getString(component_, vrs.data(), vrs.size(), pointers.data()), "fmi2GetString");
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = pointers[i] != nullptr ? pointers[i] : "";
}

void Instance::setStart(const std::string& name, const std::string& valueText) {
    const ModelVariable& v = fmu_->description().at(name);
    const unsigned vr[] = {v.valueReference};
    switch (v.type) {
    case VarType::Real: {
        const double x[] = {parseNumber<double>(valueText, name)};
        setReal(vr, x);
        break;
    }
    case VarType::Integer: {
        const int x[] = {parseNumber<int>(valueText, name)};
        setInteger(vr, x);
        break;
    }
    case VarType::Enumeration: {
        const int x[] = {enumerationValue(fmu_->description(), v, valueText)};
        setInteger(vr, x);
        break;
    }
    case VarType::Boolean: {
        if (valueText != "true" && valueText != "false" && valueText != "1" && valueText != "0")
            throw ImportError("value '" + valueText + "' for Boolean '" + name + "' is not true/false/1/0");
        const bool x[] = {valueText == "true" || valueText == "1"};
        setBoolean(vr, x);
        break;
    }
    case VarType::String: {
        const std::string x[] = {valueText};
        setString(vr, x);
        break;
    }
    }
}

void Instance::doStep(double t, double h) {
    check(fmu_->functions().doStep(component_, t, h, fmi2True), "fmi2DoStep");
    time_ = t + h;
}

void Instance::terminate() { check(fmu_->functions().terminate(component_), "fmi2Terminate"); }

void Instance::reset() {
    check(fmu_->functions().reset(component_), "fmi2Reset");
    time_ = fmu_->description().startTime.value_or(0.0);
}

template <class F>
F* Instance::provided(F* function, const char* functionName, const char* capability) const {
    if (function == nullptr)
        throw ImportError("instance '" + name() + "' (" + fmu_->description().modelIdentifier +
                          "): the FMU does not export " + functionName + " (its " + capability + " is false)");
    return function;
}

fmi2FMUstate Instance::getState() {
    fmi2FMUstate state = nullptr;
    const auto get = provided(fmu_->functions().getFMUstate, "fmi2GetFMUstate", "canGetAndSetFMUstate");
    check(get(component_, &state), "fmi2GetFMUstate");
    return state;
}
void Instance::setState(fmi2FMUstate state) {
    const auto set = provided(fmu_->functions().setFMUstate, "fmi2SetFMUstate", "canGetAndSetFMUstate");
    check(set(component_, state), "fmi2SetFMUstate");
}
void Instance::freeState(fmi2FMUstate& state) {
    const auto release = provided(fmu_->functions().freeFMUstate, "fmi2FreeFMUstate", "canGetAndSetFMUstate");
    check(release(component_, &state), "fmi2FreeFMUstate");
}

std::vector<char> Instance::serializeState(fmi2FMUstate state) {
    std::size_t size = 0;
    const auto sizeOf =
        provided(fmu_->functions().serializedFMUstateSize, "fmi2SerializedFMUstateSize", "canSerializeFMUstate");
    check(sizeOf(component_, state, &size), "fmi2SerializedFMUstateSize");
    std::vector<char> bytes(size);
    const auto serialize = provided(fmu_->functions().serializeFMUstate, "fmi2SerializeFMUstate", "canSerializeFMUstate");
    check(serialize(component_, state, bytes.data(), bytes.size()), "fmi2SerializeFMUstate");
    return bytes;
}

fmi2FMUstate Instance::deserializeState(std::span<const char> bytes) {
    fmi2FMUstate state = nullptr;
    const auto deserialize =
        provided(fmu_->functions().deSerializeFMUstate, "fmi2DeSerializeFMUstate", "canSerializeFMUstate");
    check(deserialize(component_, bytes.data(), bytes.size(), &state), "fmi2DeSerializeFMUstate");
    return state;
}

}  // namespace avcosim::importer
