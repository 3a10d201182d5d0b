// The small C++ interface a co-simulation unit implements. The export layer (fmi/src)
// turns it into the FMI 2.0 and the FMI 3.0 Co-Simulation C ABI: state machine, argument
// checks, logging, FMU state and serialisation are done there once, for every unit, and both
// model descriptions are generated from the one registration below.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace avcosim::fmi {

enum class Type { Real, Integer, Boolean, String };
enum class Causality { parameter, calculatedParameter, input, output, local, independent };
enum class Variability { constant, fixed, tunable, discrete, continuous };
enum class Initial { none, exact, approx, calculated };

// One scalar variable, bound to a member of a unit instance (FMI 3.0 types: Real is Float64,
// Integer is Int32). The start value is the value the
// member holds when it is declared, so the C++ constructor is the single source of start values.
struct VariableSpec {
    std::string name;
    Causality causality = Causality::local;
    Variability variability = Variability::continuous;
    Initial initial = Initial::none;  // none: the standard's default for the combination
    std::string unit;                 // Real only; must appear in UnitInfo::units
    std::string description;
    // Outputs: names of the inputs this output depends on directly (feedthrough).
    std::vector<std::string> dependsOn;
};

struct Variable {
    VariableSpec spec;
    Type type;
    unsigned valueReference;
    void* storage;  // double*, int*, bool* or std::string*, by type
};

// Collects the variables a unit declares; value references are given in declaration order.
class Registry {
public:
    void real(double& member, VariableSpec spec) { add(Type::Real, &member, std::move(spec)); }
    void integer(int& member, VariableSpec spec) { add(Type::Integer, &member, std::move(spec)); }
    void boolean(bool& member, VariableSpec spec) { add(Type::Boolean, &member, std::move(spec)); }
    void string(std::string& member, VariableSpec spec) { add(Type::String, &member, std::move(spec)); }
    const std::vector<Variable>& variables() const { return variables_; }

private:
    void add(Type type, void* storage, VariableSpec spec) {
        const auto vr = static_cast<unsigned>(variables_.size());
        variables_.push_back(Variable{std::move(spec), type, vr, storage});
    }
    std::vector<Variable> variables_;
};

// A unit reports a failure by throwing: the layer turns it into fmi2Error / fmi3Error (or
// fmi2Discard / fmi3Discard for a step that could be retried with a shorter step) plus a log
// message.
struct UnitError : std::runtime_error {
    using std::runtime_error::runtime_error;
};
// Thrown by doStep before it changes anything: FMI 3.0 requires a discarded step to leave the
// instance as it was (§2.2.4), and the instance stays at the step's start time.
struct StepDiscarded : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// What the layer hands a unit: where its resources are and how to log.
class Context {
public:
    virtual ~Context() = default;
    // The unpacked resources/ folder: a plain path, no trailing slash; empty when the importer
    // gave none (FMI 3.0 resourcePath NULL, for a unit with UnitInfo::needsResources false).
    virtual const std::string& resourceDirectory() const = 0;
    // The file a unit parameter names, resolved the same way for every unit: a relative name is
    // relative to resourceDirectory(), an absolute path or a file: URI (file:///abs, file:/abs,
    // file://localhost/abs, %XX escapes decoded) is taken as it is. Throws UnitError naming
    // `name` when it is empty, relative while there is no resource folder, or a bad URI.
    std::filesystem::path resourceFile(std::string_view name) const;
    virtual const std::string& instanceName() const = 0;
    // category must be one of UnitInfo::logCategories; filtered by fmi2SetDebugLogging.
    virtual void log(const char* category, const std::string& message) const = 0;
    // The relative tolerance fmi2SetupExperiment defined (toleranceDefined = true), for units
    // with an error-controlled solver; empty when the importer defined none.
    virtual std::optional<double> tolerance() const { return std::nullopt; }
};

// Byte stream for FMU state: a unit writes everything that is not a declared variable
// (internal states, random generator state, buffers) and reads it back in the same order.
// The bytes may come from outside (fmi2DeSerializeFMUstate): the reader throws UnitError for a
// truncated stream, a length beyond what is left, a double that is not finite and a bool that is
// neither 0 nor 1; the unit checks what only it knows (sizes that fit its model, codes).
class StateWriter {
public:
    void bytes(const void* data, std::size_t n);
    template <class T> void value(const T& v) { bytes(&v, sizeof v); }
    void doubles(const std::vector<double>& v);
    void text(const std::string& s);
    std::vector<char> buffer;
};
class StateReader {
public:
    StateReader(const char* data, std::size_t size) : data_(data), size_(size) {}
    void bytes(void* data, std::size_t n);
    template <class T> void value(T& v) { bytes(&v, sizeof v); }
    void value(double& v);
    void value(bool& v);
    void doubles(std::vector<double>& v);
    void text(std::string& s);
    bool atEnd() const { return pos_ == size_; }
    std::size_t remaining() const { return size_ - pos_; }

private:
    const char* data_;
    std::size_t size_;
    std::size_t pos_ = 0;
};

class Unit {
public:
    virtual ~Unit() = default;
    // Declare every variable, bound to members of this instance. Called once after construction.
    virtual void declare(Registry& registry) = 0;
    // Parameters and start values are set; load resources, build the model, compute the
    // outputs at the start time. Throws UnitError for bad parameters or resources.
    virtual void initialize(const Context& context, double startTime) = 0;
    // Called when an input changed since outputs were last computed (direct feedthrough).
    virtual void computeOutputs() {}
    // Advance from t to t + h with the current inputs; outputs at t + h afterwards.
    virtual void doStep(double t, double h) = 0;
    // End of the run (fmi2Terminate): write what outlives the run, e.g. an identified model.
    virtual void terminate() {}
    // Internal state beyond the declared variables, for fmi2Get/SetFMUstate.
    virtual void saveState(StateWriter& out) const = 0;
    virtual void loadState(StateReader& in) = 0;
};

struct DefaultExperiment {
    double startTime = 0.0;
    double stopTime = 1.0;
    double stepSize = 1e-2;
    double tolerance = 0.0;  // 0: not stated
};

struct UnitDefinition {
    std::string name;  // e.g. "m/s2"
    // SI base-unit exponents as the FMI BaseUnit element states them (kg, m, s, A, K, mol, cd, rad)
    int kg = 0, m = 0, s = 0, A = 0, K = 0, mol = 0, cd = 0, rad = 0;
};

// Static facts of a unit, the same for every instance.
struct UnitInfo {
    std::string modelName;
    std::string modelIdentifier;
    std::string guid;
    std::string description;
    std::string version = "1.0";
    bool canHandleVariableCommunicationStepSize = true;
    bool canGetAndSetFMUstate = true;
    bool canSerializeFMUstate = true;
    std::vector<std::string> logCategories;  // e.g. {"logEvents", "logStatusError"}
    std::vector<UnitDefinition> units;
    DefaultExperiment defaultExperiment;
    // Whether the unit cannot run on its defaults without its resources/ folder: then an FMI 3.0
    // instantiation without a resourcePath is refused (§2.3.1).
    bool needsResources = true;
};

}  // namespace avcosim::fmi

// Each unit's library defines these two functions; the export layer calls them.
avcosim::fmi::UnitInfo avcosimUnitInfo();
std::unique_ptr<avcosim::fmi::Unit> avcosimMakeUnit();
