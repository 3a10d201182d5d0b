#include "fmi/src/component.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fmi/variable_rules.hpp"
#include "fmi/src/log_message.hpp"

namespace avcosim::fmi {

namespace {

// What a member reads as through the C ABI.
template <class FmiValue, class Member>
FmiValue exported(const Member& member) {
    if constexpr (std::is_same_v<Member, std::string>) {
        return member.c_str();
    } else {
        return static_cast<FmiValue>(member);  // bool -> int gives fmi2True / fmi2False
    }
}

template <class Member, class FmiValue>
void assign(Member& member, FmiValue v) {
    member = static_cast<Member>(v);  // int -> bool: any non-zero fmi2Boolean is true
}

// Values the layer refuses for every unit: a NaN or infinite Real, a null string.
void checkValue(const Variable& variable, double v) {
    if (!std::isfinite(v))
        throw CallRejected("value " + std::to_string(v) + " for '" + variable.spec.name +
                           "' is not finite; the variable keeps its value");
}
// Every Integer, fmi2Boolean (an int, read as value != fmi2False) and fmi3Boolean is valid.
void checkValue(const Variable&, std::int32_t) {}
void checkValue(const Variable&, bool) {}
void checkValue(const Variable& variable, const char* v) {
    if (v == nullptr) throw CallRejected("null string for '" + variable.spec.name + "'");
}

template <class Array>
void checkArrays(const ValueReference vr[], std::size_t n, Array values) {
    if (n > 0 && (vr == nullptr || values == nullptr))
        throw CallRejected("nvr = " + std::to_string(n) + " but the " + (vr == nullptr ? "vr" : "value") +
                           " array is null");
}

}  // namespace

Component::Component(FmiVersion version, std::string instanceName, std::string resourceDirectory,
                     std::unique_ptr<LogSink> sink, bool loggingOn)
    : version_(version),
      instanceName_(std::move(instanceName)),
      resourceDirectory_(std::move(resourceDirectory)),
      sink_(std::move(sink)),
      info_(avcosimUnitInfo()),
      categories_(logCategories(info_)),
      categoryEnabled_(categories_.size(), loggingOn ? 1 : 0),
      loggingOn_(loggingOn) {
    logAllIndex_ = static_cast<std::size_t>(std::find(categories_.begin(), categories_.end(), "logAll") - categories_.begin());
    unit_ = avcosimMakeUnit();
    if (!unit_) throw UnitError("avcosimMakeUnit() returned no unit");
    registry_ = exposedVariables(*unit_, version_, time_);
    checkRegistration(info_, registry_);
    startTime_ = time_ = lastSuccessfulTime_ = info_.defaultExperiment.startTime;
}

Component::~Component() {
    for (Snapshot* s : snapshots_) delete s;
}

void Component::log(const char* category, const std::string& message) const {
    const auto it = std::find(categories_.begin(), categories_.end(), category != nullptr ? category : "");
    if (it == categories_.end())
        throw UnitError("unit logged under category '" + std::string(category != nullptr ? category : "(null)") +
                        "', which is not in its UnitInfo::logCategories");
    const auto index = static_cast<std::size_t>(it - categories_.begin());
    if (loggingOn_ && (categoryEnabled_[index] || categoryEnabled_[logAllIndex_]))
        sink_->send(Status::ok, category, message);
}

void Component::logStatus(Status status, const std::string& message) const {
    const char* category = categoryForStatus(status);
    const auto index = static_cast<std::size_t>(std::find(categories_.begin(), categories_.end(), category) - categories_.begin());
    // Errors always reach the importer: they explain a status the caller must act on.
    const bool always = status == Status::error || status == Status::fatal;
    if (always || (loggingOn_ && (categoryEnabled_[index] || categoryEnabled_[logAllIndex_])))
        sink_->send(status, category, message);
}

void Component::setDebugLogging(bool loggingOn, std::size_t nCategories, const char* const categories[]) {
    if (nCategories > 0 && categories == nullptr)
        throw CallRejected("nCategories = " + std::to_string(nCategories) + " but categories is null");
    std::vector<std::size_t> indices;
    for (std::size_t i = 0; i < nCategories; ++i) {
        const char* name = categories[i];
        const auto it = std::find(categories_.begin(), categories_.end(), name != nullptr ? name : "");
        if (it == categories_.end()) {
            std::string known;
            for (const auto& c : categories_) known += " " + c;
            throw CallRejected("unknown log category '" + std::string(name != nullptr ? name : "(null)") +
                               "'; known:" + known);
        }
        indices.push_back(static_cast<std::size_t>(it - categories_.begin()));
    }
    if (nCategories == 0) {
        std::fill(categoryEnabled_.begin(), categoryEnabled_.end(), loggingOn ? 1 : 0);
    } else {
        for (const std::size_t i : indices) categoryEnabled_[i] = loggingOn ? 1 : 0;
    }
    loggingOn_ = std::any_of(categoryEnabled_.begin(), categoryEnabled_.end(), [](char on) { return on != 0; });
}

void Component::setupExperiment(bool toleranceDefined, double tolerance, double startTime, bool stopTimeDefined,
                                double stopTime) {
    if (!std::isfinite(startTime))
        throw CallRejected("startTime " + std::to_string(startTime) + " is not finite");
    if (stopTimeDefined && !(stopTime >= startTime))
        throw CallRejected("stopTime " + std::to_string(stopTime) + " is before startTime " +
                           std::to_string(startTime));
    if (toleranceDefined && !(tolerance > 0.0))
        throw CallRejected("tolerance " + std::to_string(tolerance) + " is not positive");
    toleranceDefined_ = toleranceDefined;
    tolerance_ = toleranceDefined ? tolerance : 0.0;
    startTime_ = time_ = lastSuccessfulTime_ = startTime;
    stopTimeDefined_ = stopTimeDefined;
    stopTime_ = stopTimeDefined ? stopTime : 0.0;
}

void Component::enterInitializationMode() {
    time_ = lastSuccessfulTime_ = startTime_;
    phase_ = Phase::initializationMode;
}

void Component::exitInitializationMode() {
    ensureUnitInitialized();
    refreshOutputs();
    phase_ = Phase::stepComplete;
}

void Component::terminate() {
    // Only a unit that completed initialization has a run to finish.
    if (unitState_ == UnitState::initialized) unit_->terminate();
    phase_ = Phase::terminated;
}

void Component::reset() {
    rebuildUnit(false);
    unitState_ = UnitState::fresh;
    outputsStale_ = false;
    stopTimeDefined_ = toleranceDefined_ = false;
    startTime_ = time_ = lastSuccessfulTime_ = info_.defaultExperiment.startTime;
    phase_ = Phase::instantiated;
}

void Component::rebuildUnit(bool keepValues) {
    std::unique_ptr<Unit> unit = avcosimMakeUnit();
    if (!unit) throw UnitError("avcosimMakeUnit() returned no unit");
    Registry registry = exposedVariables(*unit, version_, time_);
    const auto& now = registry_.variables();
    const auto& fresh = registry.variables();
    if (fresh.size() != now.size())
        throw UnitError("a new unit object declared " + std::to_string(fresh.size()) + " variables instead of " +
                        std::to_string(now.size()));
    for (std::size_t i = 0; i < fresh.size(); ++i) {
        if (fresh[i].type != now[i].type || fresh[i].spec.name != now[i].spec.name)
            throw UnitError("a new unit object declared '" + fresh[i].spec.name + "' where '" + now[i].spec.name +
                            "' was declared before");
        if (!keepValues) continue;
        switch (fresh[i].type) {
        case Type::Real: *static_cast<double*>(fresh[i].storage) = *static_cast<const double*>(now[i].storage); break;
        case Type::Integer: *static_cast<int*>(fresh[i].storage) = *static_cast<const int*>(now[i].storage); break;
        case Type::Boolean: *static_cast<bool*>(fresh[i].storage) = *static_cast<const bool*>(now[i].storage); break;
        case Type::String:
            *static_cast<std::string*>(fresh[i].storage) = *static_cast<const std::string*>(now[i].storage);
            break;
        }
    }
    unit_ = std::move(unit);
    registry_ = std::move(registry);
}

void Component::ensureUnitInitialized() {
    if (unitState_ == UnitState::initialized) return;
    // Parameters changed after an earlier initialization: start over from a new object.
    if (unitState_ == UnitState::stale) rebuildUnit(true);
    unit_->initialize(*this, startTime_);
    unitState_ = UnitState::initialized;
    outputsStale_ = false;
}

void Component::refreshOutputs() {
    const bool live = phase_ == Phase::initializationMode || phase_ == Phase::stepComplete;
    if (!live) return;
    ensureUnitInitialized();
    if (outputsStale_) {
        unit_->computeOutputs();
        outputsStale_ = false;
    }
}

std::string Component::describeReference(ValueReference vr) const {
    const auto& variables = registry_.variables();
    if (vr >= variables.size())
        return "value reference " + std::to_string(vr) + " is unknown (this unit has 0.." +
               std::to_string(variables.size() - 1) + ")";
    const Variable& v = variables[vr];
    return "value reference " + std::to_string(vr) + " is '" + v.spec.name + "' of type " +
           std::string(toString(v.type, version_));
}

const Variable& Component::variable(ValueReference vr, Type type) const {
    const auto& variables = registry_.variables();
    if (vr >= variables.size() || variables[vr].type != type)
        throw CallRejected(describeReference(vr) +
                           (vr >= variables.size() ? "" : ", not " + std::string(toString(type, version_))));
    return variables[vr];
}

const Variable& Component::readable(ValueReference vr, Type type) const {
    const Variable& v = variable(vr, type);
    // Before initialization only start values exist (FMI 3.0 §2.3.2); the time is the start time.
    if (phase_ == Phase::instantiated && !hasStart(v.spec) && v.spec.causality != Causality::independent)
        throw CallRejected("variable '" + v.spec.name + "' has no start value; it is computed from Initialization "
                           "Mode on");
    return v;
}

const Variable& Component::settable(ValueReference vr, Type type) const {
    const Variable& v = variable(vr, type);
    if (!maySet(v.spec, phase_))
        throw CallRejected("variable '" + v.spec.name + "' (causality=" + std::string(toString(v.spec.causality)) +
                           ", variability=" + std::string(toString(v.spec.variability)) + ", initial=" +
                           std::string(toString(effectiveInitial(v.spec))) + ") may not be set in state " +
                           std::string(phaseName()));
    return v;
}

void Component::afterSet() {
    if (unitState_ == UnitState::fresh) return;
    if (phase_ == Phase::initializationMode) {
        // Anything but an input may change what initialize() built from it.
        unitState_ = UnitState::stale;
    }
    outputsStale_ = true;
}

template <class Member, class FmiValue>
void Component::getValues(const ValueReference vr[], std::size_t n, FmiValue values[], Type type) {
    checkArrays(vr, n, values);
    refreshOutputs();
    for (std::size_t i = 0; i < n; ++i)
        values[i] = exported<FmiValue>(*static_cast<const Member*>(readable(vr[i], type).storage));
}

template <class Member, class FmiValue>
void Component::setValues(const ValueReference vr[], std::size_t n, const FmiValue values[], Type type) {
    checkArrays(vr, n, values);
    // Every value is checked before any is written, so a rejected call changes nothing.
    for (std::size_t i = 0; i < n; ++i) checkValue(settable(vr[i], type), values[i]);
    for (std::size_t i = 0; i < n; ++i) assign(*static_cast<Member*>(registry_.variables()[vr[i]].storage), values[i]);
    if (n > 0) afterSet();
}

void Component::getReal(const ValueReference vr[], std::size_t n, double values[]) {
    getValues<double>(vr, n, values, Type::Real);
}
void Component::getInteger(const ValueReference vr[], std::size_t n, std::int32_t values[]) {
    getValues<int>(vr, n, values, Type::Integer);
}
void Component::getBoolean(const ValueReference vr[], std::size_t n, int values[]) {
    getValues<bool>(vr, n, values, Type::Boolean);
}
void Component::getBoolean(const ValueReference vr[], std::size_t n, bool values[]) {
    getValues<bool>(vr, n, values, Type::Boolean);
}
void Component::getString(const ValueReference vr[], std::size_t n, const char* values[]) {
    getValues<std::string>(vr, n, values, Type::String);
}
void Component::setReal(const ValueReference vr[], std::size_t n, const double values[]) {
    setValues<double>(vr, n, values, Type::Real);
}
void Component::setInteger(const ValueReference vr[], std::size_t n, const std::int32_t values[]) {
    setValues<int>(vr, n, values, Type::Integer);
}
void Component::setBoolean(const ValueReference vr[], std::size_t n, const int values[]) {
    setValues<bool>(vr, n, values, Type::Boolean);
}
void Component::setBoolean(const ValueReference vr[], std::size_t n, const bool values[]) {
    setValues<bool>(vr, n, values, Type::Boolean);
}
void Component::setString(const ValueReference vr[], std::size_t n, const char* const values[]) {
    setValues<std::string>(vr, n, values, Type::String);
}

Status Component::doStep(double t, double h) {
    if (!(h > 0.0) || !std::isfinite(h))
        throw CallRejected("communicationStepSize " + std::to_string(h) + " is not positive");
    // Masters compute t on their own grid: accept rounding, relative to the step and to t.
    const double slack = std::max(1e-6 * h, 64.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(t)));
    if (!std::isfinite(t) || std::abs(t - time_) > slack)
        throw CallRejected("currentCommunicationPoint " + std::to_string(t) +
                           " does not continue from the instance time " + std::to_string(time_));
    if (stopTimeDefined_ && t + h > stopTime_ + slack)
        throw CallRejected("step to " + std::to_string(t + h) + " goes past stopTime " +
                           std::to_string(stopTime_));
    try {
        unit_->doStep(t, h);
    } catch (const StepDiscarded& e) {
        if (version_ == FmiVersion::fmi2) phase_ = Phase::stepFailed;
        logStatus(Status::discard, "the step from " + std::to_string(t) + " by " + std::to_string(h) +
                                       " was discarded: " + e.what());
        return Status::discard;
    }
    outputsStale_ = false;
    time_ = lastSuccessfulTime_ = t + h;
    return Status::ok;
}

}  // namespace avcosim::fmi
