#include "tests/conformance/fmi3_tested_fmu.hpp"

#include <dlfcn.h>
#include <stdlib.h>

#include <cstring>
#include <stdexcept>
#include <tinyxml2.h>

#include "master/importer/archive.hpp"

namespace avcosim::conformance {

void collectFmi3Message(fmi3InstanceEnvironment environment, fmi3Status status, fmi3String category,
                        fmi3String message) {
    static_cast<Fmi3Messages*>(environment)
        ->lines.push_back(std::string(toString(static_cast<Status>(status))) + " [" +
                          (category != nullptr ? category : "") + "] " + (message != nullptr ? message : ""));
}

namespace {

std::runtime_error failure(const std::filesystem::path& fmu, const std::string& why) {
    return std::runtime_error(fmu.string() + ": " + why);
}

// The standard's default variability (FMI 3.0 §2.4.7.4) when the attribute is absent.
std::string defaultVariability(const std::string& type, const std::string& causality) {
    if (causality == "parameter" || causality == "calculatedParameter" || causality == "structuralParameter")
        return "fixed";
    return type == "Float64" || type == "Float32" ? "continuous" : "discrete";
}

std::optional<double> number(const tinyxml2::XMLElement* e, const char* attribute) {
    double value = 0.0;
    if (e == nullptr || e->QueryDoubleAttribute(attribute, &value) != tinyxml2::XML_SUCCESS) return std::nullopt;
    return value;
}

TestedDescription parse(const std::filesystem::path& xml, const std::filesystem::path& fmu) {
    tinyxml2::XMLDocument doc;
    if (doc.LoadFile(xml.c_str()) != tinyxml2::XML_SUCCESS) throw failure(fmu, "modelDescription.xml does not parse");
    const tinyxml2::XMLElement* root = doc.RootElement();
    const char* version = root->Attribute("fmiVersion");
    if (version == nullptr || std::strncmp(version, "3.", 2) != 0) throw failure(fmu, "fmiVersion is not 3.x");
    const tinyxml2::XMLElement* cs = root->FirstChildElement("CoSimulation");
    if (cs == nullptr || cs->Attribute("modelIdentifier") == nullptr)
        throw failure(fmu, "no <CoSimulation modelIdentifier=...>");
    TestedDescription d;
    d.fmiVersion = 3;
    d.instantiationToken = root->Attribute("instantiationToken") != nullptr ? root->Attribute("instantiationToken") : "";
    d.modelIdentifier = cs->Attribute("modelIdentifier");
    d.canGetAndSetFMUState = cs->BoolAttribute("canGetAndSetFMUState", false);
    d.canSerializeFMUState = cs->BoolAttribute("canSerializeFMUState", false);
    d.canHandleVariableCommunicationStepSize = cs->BoolAttribute("canHandleVariableCommunicationStepSize", false);
    const tinyxml2::XMLElement* experiment = root->FirstChildElement("DefaultExperiment");
    d.startTime = number(experiment, "startTime").value_or(0.0);
    d.stepSize = number(experiment, "stepSize").value_or(1e-3);
    d.stopTime = number(experiment, "stopTime");
    const tinyxml2::XMLElement* variables = root->FirstChildElement("ModelVariables");
    for (const auto* v = variables != nullptr ? variables->FirstChildElement() : nullptr; v != nullptr;
         v = v->NextSiblingElement()) {
        const std::string type = v->Name();
        TestedVariable t;
        if (type == "Float64") t.kind = Kind::Float64;
        else if (type == "Int32") t.kind = Kind::Int32;
        else if (type == "Boolean") t.kind = Kind::Boolean;
        else if (type == "String") t.kind = Kind::String;
        else throw failure(fmu, "variable type " + type + " is not one the suite exercises");
        t.name = v->Attribute("name") != nullptr ? v->Attribute("name") : "";
        t.valueReference = v->UnsignedAttribute("valueReference");
        t.causality = v->Attribute("causality") != nullptr ? v->Attribute("causality") : "local";
        t.variability = v->Attribute("variability") != nullptr ? v->Attribute("variability")
                                                               : defaultVariability(type, t.causality);
        if (t.kind == Kind::String) {
            if (const auto* start = v->FirstChildElement("Start"))
                t.start = start->Attribute("value") != nullptr ? start->Attribute("value") : "";
        } else if (const char* start = v->Attribute("start")) {
            t.start = start;
        }
        d.variables.push_back(std::move(t));
    }
    return d;
}

class Fmi3Instance final : public TestedInstance {
public:
    Fmi3Instance(const Fmi3TestedFmu& fmu, const std::string& name) : f_(fmu.functions()) {
        instance_ = f_.InstantiateCoSimulation(name.c_str(), fmu.description().instantiationToken.c_str(),
                                               fmu.resourcePath().c_str(), fmi3False, fmi3False, fmi3False, fmi3False,
                                               nullptr, 0, &messages_, collectFmi3Message, nullptr);
        if (instance_ == nullptr) {
            std::string why;
            for (const auto& line : messages_.lines) why += "\n  " + line;
            throw std::runtime_error("fmi3InstantiateCoSimulation of '" + name + "' returned NULL" + why);
        }
    }
    ~Fmi3Instance() override { f_.FreeInstance(instance_); }

    Status enterInitializationMode(double startTime, std::optional<double> stopTime) override {
        return status(f_.EnterInitializationMode(instance_, fmi3False, 0.0, startTime, stopTime.has_value(),
                                                 stopTime.value_or(0.0)));
    }
    Status exitInitializationMode() override { return status(f_.ExitInitializationMode(instance_)); }
    Status doStep(double t, double h) override {
        bool eventHandlingNeeded = true, terminateSimulation = true, earlyReturn = true;
        return status(f_.DoStep(instance_, t, h, fmi3True, &eventHandlingNeeded, &terminateSimulation, &earlyReturn,
                                &lastSuccessfulTime_));
    }
    Status terminate() override { return status(f_.Terminate(instance_)); }
    Status reset() override { return status(f_.Reset(instance_)); }
    Status getFloat64(const unsigned vr[], std::size_t n, double values[]) override {
        return status(f_.GetFloat64(instance_, vr, n, values, n));
    }
    Status setFloat64(const unsigned vr[], std::size_t n, const double values[]) override {
        return status(f_.SetFloat64(instance_, vr, n, values, n));
    }
    Status getInt32(const unsigned vr[], std::size_t n, int values[]) override {
        return status(f_.GetInt32(instance_, vr, n, values, n));
    }
    Status setInt32(const unsigned vr[], std::size_t n, const int values[]) override {
        return status(f_.SetInt32(instance_, vr, n, values, n));
    }
    Status getBoolean(const unsigned vr[], std::size_t n, bool values[]) override {
        return status(f_.GetBoolean(instance_, vr, n, values, n));
    }
    Status setBoolean(const unsigned vr[], std::size_t n, const bool values[]) override {
        return status(f_.SetBoolean(instance_, vr, n, values, n));
    }
    Status getString(const unsigned vr[], std::size_t n, const char* values[]) override {
        return status(f_.GetString(instance_, vr, n, values, n));
    }
    Status setString(const unsigned vr[], std::size_t n, const char* const values[]) override {
        return status(f_.SetString(instance_, vr, n, values, n));
    }
    Status getState(void** state) override { return status(f_.GetFMUState(instance_, state)); }
    Status setState(void* state) override { return status(f_.SetFMUState(instance_, state)); }
    Status freeState(void** state) override { return status(f_.FreeFMUState(instance_, state)); }
    Status serializedStateSize(void* state, std::size_t* size) override {
        return status(f_.SerializedFMUStateSize(instance_, state, size));
    }
    Status serializeState(void* state, char bytes[], std::size_t size) override {
        return status(f_.SerializeFMUState(instance_, state, reinterpret_cast<fmi3Byte*>(bytes), size));
    }
    Status deserializeState(const char bytes[], std::size_t size, void** state) override {
        return status(f_.DeserializeFMUState(instance_, reinterpret_cast<const fmi3Byte*>(bytes), size, state));
    }
    Status setDebugLogging(bool loggingOn, std::size_t n, const char* const categories[]) override {
        return status(f_.SetDebugLogging(instance_, loggingOn, n, categories));
    }
    Status lastSuccessfulTime(double* time) override {
        if (time == nullptr) return Status::error;  // FMI 3.0 has no status query; nothing to ask the FMU
        *time = lastSuccessfulTime_;
        return Status::ok;
    }
    void* handle() const override { return instance_; }
    const std::vector<std::string>& messages() const override { return messages_.lines; }

private:
    static Status status(fmi3Status s) { return static_cast<Status>(s); }

    const Fmi3Functions& f_;
    Fmi3Messages messages_;
    fmi3Instance instance_ = nullptr;
    double lastSuccessfulTime_ = 0.0;
};

}  // namespace

Fmi3TestedFmu::Fmi3TestedFmu(const std::filesystem::path& fmu) {
    std::string pattern = (std::filesystem::temp_directory_path() / "avcosim-fmi3-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) throw failure(fmu, "cannot create a temporary folder " + pattern);
    directory_ = pattern;
    try {
        importer::extractArchive(fmu, directory_);
        description_ = parse(directory_ / "modelDescription.xml", fmu);
        resourcePath_ = (directory_ / "resources").string() + "/";
        const auto binary = directory_ / "binaries" / "x86_64-linux" / (description_.modelIdentifier + ".so");
        library_ = dlopen(binary.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (library_ == nullptr) throw failure(fmu, std::string("cannot load ") + binary.string() + ": " + dlerror());
        std::string missing;
#define AVCOSIM_FMI3_RESOLVE(name)                                                                   \
    functions_.name = reinterpret_cast<fmi3##name##TYPE*>(dlsym(library_, "fmi3" #name));            \
    if (functions_.name == nullptr) missing += " fmi3" #name;
        AVCOSIM_FMI3_FUNCTIONS(AVCOSIM_FMI3_RESOLVE)
#undef AVCOSIM_FMI3_RESOLVE
        if (!missing.empty()) throw failure(fmu, "the library lacks" + missing);
    } catch (...) {
        release();  // the destructor does not run for an object that never finished construction
        throw;
    }
}

Fmi3TestedFmu::~Fmi3TestedFmu() { release(); }

void Fmi3TestedFmu::release() {
    if (library_ != nullptr) dlclose(library_);
    library_ = nullptr;
    std::error_code ignored;  // a left-over temporary folder is harmless
    if (!directory_.empty()) std::filesystem::remove_all(directory_, ignored);
    directory_.clear();
}

std::unique_ptr<TestedInstance> Fmi3TestedFmu::instantiate(const std::string& instanceName) {
    return std::make_unique<Fmi3Instance>(*this, instanceName);
}

}  // namespace avcosim::conformance
