#include "master/importer/instance.hpp"

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <charconv>
#include <cstdarg>
#include <cstdio>
#include <iostream>
#include <utility>

#include "master/importer/unit_call.hpp"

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
    {
        const UnitCallScope scope(sink_->instanceName.c_str(), md.modelIdentifier.c_str(), "fmi2Instantiate", time_);
        component_ = fmu_->functions().instantiate(sink_->instanceName.c_str(), fmi2CoSimulation, md.guid.c_str(),
                                                   fmu_->resourceUri().c_str(), &sink_->callbacks, fmi2False,
                                                   debugLogging ? fmi2True : fmi2False);
    }
    if (component_ == nullptr) {
        std::string why;
        for (const auto& line : sink_->lines) why += "\n  " + line;
        throw FmiCallError("instance '" + sink_->instanceName + "' of " + fmu_->file().string() +
                               ": fmi2Instantiate returned null" + why,
                           fmi2Error);
    }
}

Instance::~Instance() { release(); }

void Instance::release() noexcept {
    if (component_ == nullptr) return;
    if (fmu_->fatal()) {
        // FMI 2.0 allows not even fmi2FreeInstance after fmi2Fatal: the instance is abandoned, and
        // stays referenced so that a leak checker sees it was kept on purpose.
        static std::vector<fmi2Component> abandoned;
        abandoned.push_back(std::exchange(component_, nullptr));
        return;
    }
    const UnitCallScope scope(sink_->instanceName.c_str(), fmu_->description().modelIdentifier.c_str(),
                              "fmi2FreeInstance", time_);
    fmu_->functions().freeInstance(std::exchange(component_, nullptr));
}

Instance::Instance(Instance&& other) noexcept
    : fmu_(std::move(other.fmu_)),
      sink_(std::move(other.sink_)),
      component_(std::exchange(other.component_, nullptr)),
      time_(other.time_),
      booleans_(std::move(other.booleans_)) {}

Instance& Instance::operator=(Instance&& other) noexcept {
    if (this != &other) {
        release();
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
    if (status == fmi2Fatal) fmu_->setFatal();
    throw FmiCallError(failure(status, function, ""), status);
}

std::string Instance::failure(fmi2Status status, const char* function, const std::string& detail) const {
    std::string text = "instance '" + name() + "' (" + fmu_->description().modelIdentifier + "): " + function +
                       " returned fmi2" + statusName(status) + " at t=" + std::to_string(time_) + detail;
    const auto& lines = sink_->lines;
    const std::size_t shown = std::min<std::size_t>(lines.size(), 8);
    if (shown > 0) text += "; last messages:";
    for (std::size_t i = lines.size() - shown; i < lines.size(); ++i) text += "\n  " + lines[i];
    return text;
}

template <class F, class... Arguments>
fmi2Status Instance::callUnchecked(const char* function, F* f, Arguments... arguments) {
    if (fmu_->fatal())
        throw FmiCallError("instance '" + name() + "' (" + fmu_->description().modelIdentifier + "): " + function +
                               " not called: an instance of this FMU returned fmi2Fatal, after which FMI 2.0 allows "
                               "no further call",
                           fmi2Fatal);
    const UnitCallScope scope(sink_->instanceName.c_str(), fmu_->description().modelIdentifier.c_str(), function,
                              time_);
    return f(arguments...);
}

template <class F, class... Arguments>
void Instance::call(const char* function, F* f, Arguments... arguments) {
    check(callUnchecked(function, f, arguments...), function);
}

void Instance::setDebugLogging(bool loggingOn, const std::vector<std::string>& categories) {
    std::vector<fmi2String> names;
    for (const auto& c : categories) names.push_back(c.c_str());
    call("fmi2SetDebugLogging", fmu_->functions().setDebugLogging, component_, loggingOn ? fmi2True : fmi2False, names.size(), names.data());
}

void Instance::setupExperiment(double start, std::optional<double> stop, std::optional<double> tolerance) {
    call("fmi2SetupExperiment", fmu_->functions().setupExperiment, component_, tolerance ? fmi2True : fmi2False, tolerance.value_or(0.0), start,
                                            stop ? fmi2True : fmi2False, stop.value_or(0.0));
    time_ = start;
}

void Instance::enterInitializationMode() {
    call("fmi2EnterInitializationMode", fmu_->functions().enterInitializationMode, component_);
}
void Instance::exitInitializationMode() {
    call("fmi2ExitInitializationMode", fmu_->functions().exitInitializationMode, component_);
}

void Instance::setReal(std::span<const unsigned> vrs, std::span<const double> values) {
    requireSameSize(vrs, values, "setReal");
    call("fmi2SetReal", fmu_->functions().setReal, component_, vrs.data(), vrs.size(), values.data());
}
void Instance::getReal(std::span<const unsigned> vrs, std::span<double> values) {
    requireSameSize(vrs, values, "getReal");
    call("fmi2GetReal", fmu_->functions().getReal, component_, vrs.data(), vrs.size(), values.data());
}
void Instance::setInteger(std::span<const unsigned> vrs, std::span<const int> values) {
    requireSameSize(vrs, values, "setInteger");
    call("fmi2SetInteger", fmu_->functions().setInteger, component_, vrs.data(), vrs.size(), values.data());
}
void Instance::getInteger(std::span<const unsigned> vrs, std::span<int> values) {
    requireSameSize(vrs, values, "getInteger");
    call("fmi2GetInteger", fmu_->functions().getInteger, component_, vrs.data(), vrs.size(), values.data());
}

std::vector<int>& Instance::booleanBuffer(std::size_t n) {
    booleans_.resize(n);
    return booleans_;
}

void Instance::setBoolean(std::span<const unsigned> vrs, std::span<const bool> values) {
    requireSameSize(vrs, values, "setBoolean");
    auto& buffer = booleanBuffer(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) buffer[i] = values[i] ? fmi2True : fmi2False;
    call("fmi2SetBoolean", fmu_->functions().setBoolean, component_, vrs.data(), vrs.size(), buffer.data());
}
void Instance::getBoolean(std::span<const unsigned> vrs, std::span<bool> values) {
    requireSameSize(vrs, values, "getBoolean");
    auto& buffer = booleanBuffer(values.size());
    call("fmi2GetBoolean", fmu_->functions().getBoolean, component_, vrs.data(), vrs.size(), buffer.data());
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = buffer[i] != fmi2False;
}

void Instance::setString(std::span<const unsigned> vrs, std::span<const std::string> values) {
    requireSameSize(vrs, values, "setString");
    std::vector<fmi2String> pointers;
    for (const auto& v : values) pointers.push_back(v.c_str());
    call("fmi2SetString", fmu_->functions().setString, component_, vrs.data(), vrs.size(), pointers.data());
}
void Instance::getString(std::span<const unsigned> vrs, std::span<std::string> values) {
    requireSameSize(vrs, values, "getString");
    std::vector<fmi2String> pointers(vrs.size(), nullptr);
    call("fmi2GetString", fmu_->functions().getString, component_, vrs.data(), vrs.size(), pointers.data());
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
    const fmi2Status status = callUnchecked("fmi2DoStep", fmu_->functions().doStep, component_, t, h, fmi2True);
    if (status == fmi2Discard) throw FmiCallError(failure(status, "fmi2DoStep", discardDetail()), status);
    check(status, "fmi2DoStep");
    time_ = t + h;
}

// FMI 2.0 §4.2.3: after fmi2Discard the unit tells how far it got (fmi2LastSuccessfulTime) and
// whether it asks to end the simulation (fmi2Terminated). Redoing the step shorter would need its
// state saved before every step and a grid that is not fixed, which this master does not do.
std::string Instance::discardDetail() {
    std::string detail;
    fmi2Real reached = 0.0;
    if (callUnchecked("fmi2GetRealStatus", fmu_->functions().getRealStatus, component_, fmi2LastSuccessfulTime,
                      &reached) == fmi2OK)
        detail += " (it reached t=" + std::to_string(reached) + ")";
    fmi2Boolean terminated = fmi2False;
    if (callUnchecked("fmi2GetBooleanStatus", fmu_->functions().getBooleanStatus, component_, fmi2Terminated,
                      &terminated) == fmi2OK &&
        terminated != fmi2False)
        detail += " and asks to end the simulation";
    return detail + ": the master does not redo steps on its fixed grid, so the run stops here";
}

void Instance::terminate() { call("fmi2Terminate", fmu_->functions().terminate, component_); }

void Instance::reset() {
    call("fmi2Reset", fmu_->functions().reset, component_);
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
    call("fmi2GetFMUstate", get, component_, &state);
    return state;
}
void Instance::setState(fmi2FMUstate state) {
    const auto set = provided(fmu_->functions().setFMUstate, "fmi2SetFMUstate", "canGetAndSetFMUstate");
    call("fmi2SetFMUstate", set, component_, state);
}
void Instance::freeState(fmi2FMUstate& state) {
    const auto release = provided(fmu_->functions().freeFMUstate, "fmi2FreeFMUstate", "canGetAndSetFMUstate");
    call("fmi2FreeFMUstate", release, component_, &state);
}

std::vector<char> Instance::serializeState(fmi2FMUstate state) {
    std::size_t size = 0;
    const auto sizeOf =
        provided(fmu_->functions().serializedFMUstateSize, "fmi2SerializedFMUstateSize", "canSerializeFMUstate");
    call("fmi2SerializedFMUstateSize", sizeOf, component_, state, &size);
    std::vector<char> bytes(size);
    const auto serialize = provided(fmu_->functions().serializeFMUstate, "fmi2SerializeFMUstate", "canSerializeFMUstate");
    call("fmi2SerializeFMUstate", serialize, component_, state, bytes.data(), bytes.size());
    return bytes;
}

fmi2FMUstate Instance::deserializeState(std::span<const char> bytes) {
    fmi2FMUstate state = nullptr;
    const auto deserialize =
        provided(fmu_->functions().deSerializeFMUstate, "fmi2DeSerializeFMUstate", "canSerializeFMUstate");
    call("fmi2DeSerializeFMUstate", deserialize, component_, bytes.data(), bytes.size(), &state);
    return state;
}

}  // namespace avcosim::importer
