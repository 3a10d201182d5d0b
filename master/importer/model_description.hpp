// What the importer reads from an FMI 2.0 modelDescription.xml.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace avcosim::importer {

enum class VarType { Real, Integer, Boolean, String, Enumeration };

struct ModelVariable {
    std::string name;
    unsigned valueReference = 0;
    VarType type = VarType::Real;
    // As written, or the standard's default when the attribute is absent: causality "local",
    // variability "continuous", initial by the §2.2.7 table ("" for inputs and independent).
    std::string causality, variability, initial;
    std::optional<std::string> start;
    std::string unit, description;
};

struct ModelDescription {
    std::string fmiVersion, modelName, guid, modelIdentifier /* of the CoSimulation element */;
    bool canHandleVariableCommunicationStepSize = false;
    bool canGetAndSetFMUstate = false;
    bool canSerializeFMUstate = false;
    std::vector<ModelVariable> variables;
    std::optional<double> startTime, stopTime, stepSize, tolerance;
    std::vector<std::string> logCategories;

    const ModelVariable* find(std::string_view name) const;  // nullptr if absent
    const ModelVariable& at(std::string_view name) const;    // throws ImportError naming the variable
};

std::string_view toString(VarType type);

// Throws ImportError naming the file and the problem (unreadable, not FMI 2.0, no CoSimulation
// element, a variable without name/valueReference/type, duplicate names).
ModelDescription parseModelDescription(const std::filesystem::path& xml);

}  // namespace avcosim::importer
