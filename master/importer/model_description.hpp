// What the importer reads from an FMI 2.0 modelDescription.xml.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace avcosim::importer {

enum class VarType { Real, Integer, Boolean, String, Enumeration };

struct EnumerationItem {
    std::string name;
    int value = 0;
};

// A TypeDefinitions/SimpleType: what a variable naming it as declaredType inherits.
struct SimpleType {
    std::string name;
    VarType type = VarType::Real;
    std::string unit;                    // Real only
    std::vector<EnumerationItem> items;  // Enumeration only
};

struct ModelVariable {
    std::string name;
    unsigned valueReference = 0;
    VarType type = VarType::Real;
    // As written, or the standard's default when the attribute is absent: causality "local",
    // variability "continuous", initial by the §2.2.7 table ("" for inputs and independent).
    std::string causality, variability, initial;
    std::optional<std::string> start;
    std::string declaredType;
    std::string unit;  // the variable's own, else its declared type's
    std::string description;
    // Real: index (0-based, into ModelDescription::variables) of the variable this one is the
    // derivative of, from the `derivative` attribute.
    std::optional<std::size_t> derivativeOf;
    // Outputs (ModelStructure/Outputs): indices (0-based) of the variables this output depends on
    // directly. Absent when the description gives no `dependencies` attribute, which the standard
    // reads as "may depend on every input"; empty when it says there are none.
    std::optional<std::vector<std::size_t>> dependencies;
    std::vector<std::string> dependenciesKind;  // parallel to *dependencies when given
};

struct ModelDescription {
    std::string fmiVersion, modelName, guid, modelIdentifier /* of the CoSimulation element */;
    std::string variableNamingConvention = "flat";
    bool canHandleVariableCommunicationStepSize = false;
    bool canGetAndSetFMUstate = false;
    bool canSerializeFMUstate = false;
    bool canInterpolateInputs = false;
    bool providesDirectionalDerivative = false;
    bool canRunAsynchronuously = false;
    int maxOutputDerivativeOrder = 0;
    std::vector<SimpleType> typeDefinitions;
    std::vector<ModelVariable> variables;
    std::optional<double> startTime, stopTime, stepSize, tolerance;
    std::vector<std::string> logCategories;

    const ModelVariable* find(std::string_view name) const;  // nullptr if absent
    const ModelVariable& at(std::string_view name) const;    // throws ImportError naming the variable
    const SimpleType* findType(std::string_view name) const;  // nullptr if absent
    // Whether output `output` may change with input `input` at the same communication point
    // (direct feedthrough): listed among its dependencies, or no dependencies given.
    bool dependsDirectly(const ModelVariable& output, std::size_t inputIndex) const;
};

std::string_view toString(VarType type);

// Throws ImportError naming the file and the problem (unreadable, not FMI 2.0, no CoSimulation
// element, a variable without name/valueReference/type, duplicate names, a declaredType that is
// not defined, a ModelStructure index out of range or naming a variable that is not an output).
ModelDescription parseModelDescription(const std::filesystem::path& xml);

}  // namespace avcosim::importer
