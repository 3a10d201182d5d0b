#include "tests/conformance/fmi2_tested_fmu.hpp"

#include <cstdarg>
#include <cstdio>
#include <stdexcept>

namespace avcosim::conformance {

namespace {

Kind kindOf(importer::VarType type) {
    switch (type) {
    case importer::VarType::Real: return Kind::Float64;
    case importer::VarType::Integer:
    case importer::VarType::Enumeration: return Kind::Int32;
    case importer::VarType::Boolean: return Kind::Boolean;
    case importer::VarType::String: return Kind::String;
    }
    return Kind::Float64;
}

void collect(fmi2ComponentEnvironment environment, fmi2String, fmi2Status status, fmi2String category,
             fmi2String message, ...) {
    char text[4096];
    va_list args;
    va_start(args, message);
    std::vsnprintf(text, sizeof text, message != nullptr ? message : "", args);
    va_end(args);
    static_cast<std::vector<std::string>*>(environment)
        ->push_back(std::string(toString(static_cast<Status>(status))) + " [" + (category != nullptr ? category : "") +
                    "] " + text);
}

Status status(fmi2Status s) { return static_cast<Status>(s); }

class Fmi2Instance final : public TestedInstance {
public:
    Fmi2Instance(std::shared_ptr<importer::Fmu> fmu, const std::string& name) : fmu_(std::move(fmu)) {
        callbacks_ = {collect, std::calloc, std::free, nullptr, &messages_};
        component_ = f().instantiate(name.c_str(), fmi2CoSimulation, fmu_->description().guid.c_str(),
                                     fmu_->resourceUri().c_str(), &callbacks_, fmi2False, fmi2False);
        if (component_ == nullptr) {
            std::string why;
            for (const auto& line : messages_) why += "\n  " + line;
            throw std::runtime_error("fmi2Instantiate of '" + name + "' returned NULL" + why);
        }
    }
    ~Fmi2Instance() override { f().freeInstance(component_); }

    Status enterInitializationMode(double startTime, std::optional<double> stopTime) override {
        const fmi2Status setup = f().setupExperiment(component_, fmi2False, 0.0, startTime, stopTime.has_value(),
                                                     stopTime.value_or(0.0));
        return setup > fmi2Warning ? status(setup) : status(f().enterInitializationMode(component_));
    }
    Status exitInitializationMode() override { return status(f().exitInitializationMode(component_)); }
    Status doStep(double t, double h) override { return status(f().doStep(component_, t, h, fmi2True)); }
    Status terminate() override { return status(f().terminate(component_)); }
    Status reset() override { return status(f().reset(component_)); }
    Status getFloat64(const unsigned vr[], std::size_t n, double values[]) override {
        return status(f().getReal(component_, vr, n, values));
    }
    Status setFloat64(const unsigned vr[], std::size_t n, const double values[]) override {
        return status(f().setReal(component_, vr, n, values));
    }
    Status getInt32(const unsigned vr[], std::size_t n, int values[]) override {
        return status(f().getInteger(component_, vr, n, values));
    }
    Status setInt32(const unsigned vr[], std::size_t n, const int values[]) override {
        return status(f().setInteger(component_, vr, n, values));
    }
    Status getBoolean(const unsigned vr[], std::size_t n, bool values[]) override {
        std::vector<fmi2Boolean> flags(n);
        const fmi2Status s = f().getBoolean(component_, vr, n, values != nullptr ? flags.data() : nullptr);
        for (std::size_t i = 0; i < n && values != nullptr; ++i) values[i] = flags[i] != fmi2False;
        return status(s);
    }
    Status setBoolean(const unsigned vr[], std::size_t n, const bool values[]) override {
        std::vector<fmi2Boolean> flags(n);
        for (std::size_t i = 0; i < n && values != nullptr; ++i) flags[i] = values[i] ? fmi2True : fmi2False;
        return status(f().setBoolean(component_, vr, n, values != nullptr ? flags.data() : nullptr));
    }
    Status getString(const unsigned vr[], std::size_t n, const char* values[]) override {
        return status(f().getString(component_, vr, n, values));
    }
    Status setString(const unsigned vr[], std::size_t n, const char* const values[]) override {
        return status(f().setString(component_, vr, n, values));
    }
    Status getState(void** state) override { return status(f().getFMUstate(component_, state)); }
    Status setState(void* state) override { return status(f().setFMUstate(component_, state)); }
    Status freeState(void** state) override { return status(f().freeFMUstate(component_, state)); }
    Status serializedStateSize(void* state, std::size_t* size) override {
        return status(f().serializedFMUstateSize(component_, state, size));
    }
    Status serializeState(void* state, char bytes[], std::size_t size) override {
        return status(f().serializeFMUstate(component_, state, bytes, size));
    }
    Status deserializeState(const char bytes[], std::size_t size, void** state) override {
        return status(f().deSerializeFMUstate(component_, bytes, size, state));
    }
    Status setDebugLogging(bool loggingOn, std::size_t n, const char* const categories[]) override {
        return status(f().setDebugLogging(component_, loggingOn, n, categories));
    }
    Status lastSuccessfulTime(double* time) override {
        return status(f().getRealStatus(component_, fmi2LastSuccessfulTime, time));
    }
    void* handle() const override { return component_; }
    const std::vector<std::string>& messages() const override { return messages_; }

private:
    const importer::Fmi2Functions& f() const { return fmu_->functions(); }

    std::shared_ptr<importer::Fmu> fmu_;
    std::vector<std::string> messages_;
    fmi2CallbackFunctions callbacks_{};
    fmi2Component component_ = nullptr;
};

}  // namespace

Fmi2TestedFmu::Fmi2TestedFmu(const std::filesystem::path& fmu) : fmu_(importer::Fmu::load(fmu)) {
    const importer::ModelDescription& md = fmu_->description();
    description_.fmiVersion = 2;
    description_.instantiationToken = md.guid;
    description_.modelIdentifier = md.modelIdentifier;
    description_.startTime = md.startTime.value_or(0.0);
    description_.stepSize = md.stepSize.value_or(1e-3);
    description_.stopTime = md.stopTime;
    description_.canGetAndSetFMUState = md.canGetAndSetFMUstate;
    description_.canSerializeFMUState = md.canSerializeFMUstate;
    description_.canHandleVariableCommunicationStepSize = md.canHandleVariableCommunicationStepSize;
    for (const importer::ModelVariable& v : md.variables)
        description_.variables.push_back({v.name, v.valueReference, kindOf(v.type), v.causality, v.variability, v.start});
}

std::unique_ptr<TestedInstance> Fmi2TestedFmu::instantiate(const std::string& instanceName) {
    return std::make_unique<Fmi2Instance>(fmu_, instanceName);
}

}  // namespace avcosim::conformance
