// The FMU under test as the conformance suite sees it, whatever its FMI version: what its model
// description says, and instances whose calls return the raw status. The checks both versions
// share are written once against this interface; what only one version has is tested through
// that version's own function table (fmi2_tested_fmu.hpp, fmi3_tested_fmu.hpp).
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace avcosim::conformance {

// fmi2Status and fmi3Status share their numbering, so the suite compares against these.
enum class Status : int { ok = 0, warning = 1, discard = 2, error = 3, fatal = 4, pending = 5 };
const char* toString(Status status);

// The variable types the units use (FMI 2.0 Real/Integer/Enumeration/Boolean/String,
// FMI 3.0 Float64/Int32/Boolean/String).
enum class Kind { Float64, Int32, Boolean, String };

struct TestedVariable {
    std::string name;
    unsigned valueReference = 0;
    Kind kind = Kind::Float64;
    std::string causality, variability;  // as written, or the standard's default
    std::optional<std::string> start;
};

struct TestedDescription {
    int fmiVersion = 2;  // 2 or 3
    std::string instantiationToken;  // FMI 2.0: the GUID
    std::string modelIdentifier;
    double startTime = 0.0;
    double stepSize = 1e-3;
    std::optional<double> stopTime;
    bool canGetAndSetFMUState = false;
    bool canSerializeFMUState = false;
    bool canHandleVariableCommunicationStepSize = false;
    std::vector<TestedVariable> variables;
    const TestedVariable* find(std::string_view name) const;  // nullptr if absent
};

// One instance. Every call returns the status the FMU gave; nothing is checked here.
class TestedInstance {
public:
    virtual ~TestedInstance() = default;
    // FMI 2.0: fmi2SetupExperiment then fmi2EnterInitializationMode; FMI 3.0: the one call.
    virtual Status enterInitializationMode(double startTime, std::optional<double> stopTime = std::nullopt) = 0;
    virtual Status exitInitializationMode() = 0;
    virtual Status doStep(double t, double h) = 0;
    virtual Status terminate() = 0;
    virtual Status reset() = 0;
    virtual Status getFloat64(const unsigned vr[], std::size_t n, double values[]) = 0;
    virtual Status setFloat64(const unsigned vr[], std::size_t n, const double values[]) = 0;
    virtual Status getInt32(const unsigned vr[], std::size_t n, int values[]) = 0;
    virtual Status setInt32(const unsigned vr[], std::size_t n, const int values[]) = 0;
    virtual Status getBoolean(const unsigned vr[], std::size_t n, bool values[]) = 0;
    virtual Status setBoolean(const unsigned vr[], std::size_t n, const bool values[]) = 0;
    virtual Status getString(const unsigned vr[], std::size_t n, const char* values[]) = 0;
    virtual Status setString(const unsigned vr[], std::size_t n, const char* const values[]) = 0;
    virtual Status getState(void** state) = 0;
    virtual Status setState(void* state) = 0;
    virtual Status freeState(void** state) = 0;
    virtual Status serializedStateSize(void* state, std::size_t* size) = 0;
    virtual Status serializeState(void* state, char bytes[], std::size_t size) = 0;
    virtual Status deserializeState(const char bytes[], std::size_t size, void** state) = 0;
    virtual Status setDebugLogging(bool loggingOn, std::size_t nCategories, const char* const categories[]) = 0;
    // FMI 2.0: fmi2GetRealStatus(fmi2LastSuccessfulTime); FMI 3.0: what the last fmi3DoStep wrote.
    virtual Status lastSuccessfulTime(double* time) = 0;
    // The instance handle (fmi2Component / fmi3Instance) for version-specific raw calls.
    virtual void* handle() const = 0;
    // Every message the FMU logged for this instance, oldest first.
    virtual const std::vector<std::string>& messages() const = 0;
};

class TestedFmu {
public:
    virtual ~TestedFmu() = default;
    // Unpacks the FMU and loads its library; the version is read from modelDescription.xml.
    // Throws std::runtime_error saying what is wrong with the file.
    static std::shared_ptr<TestedFmu> load(const std::filesystem::path& fmu);
    virtual const TestedDescription& description() const = 0;
    // The unpacked resources/ folder the instances are given.
    virtual std::filesystem::path resourceDirectory() const = 0;
    // Throws std::runtime_error with the FMU's messages when the instantiation returns NULL.
    virtual std::unique_ptr<TestedInstance> instantiate(const std::string& instanceName) = 0;
};

}  // namespace avcosim::conformance
