#include <algorithm>
#include <charconv>
#include <tinyxml2.h>

#include "fmi/model_description.hpp"
#include "fmi/variable_rules.hpp"

namespace avcosim::fmi {

namespace {

std::string shortest(double value) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

std::string startText(const Variable& v) {
    switch (v.type) {
    case Type::Real: return shortest(*static_cast<const double*>(v.storage));
    case Type::Integer: return std::to_string(*static_cast<const int*>(v.storage));
    case Type::Boolean: return *static_cast<const bool*>(v.storage) ? "true" : "false";
    case Type::String: return *static_cast<const std::string*>(v.storage);
    }
    return {};
}

const char* flag(bool value) { return value ? "true" : "false"; }

// The parts both versions share (units, log categories, default experiment) are written once;
// the root attributes, the <CoSimulation> element, the variables and the model structure follow
// each version's schema (FMI 2.0 §2.2, FMI 3.0 §2.4 and §4.4).
class Writer {
public:
    Writer(const UnitInfo& info, const Registry& registry, FmiVersion version)
        : info_(info), variables_(registry.variables()), fmi3_(version == FmiVersion::fmi3) {}

    std::string text() {
        doc_.InsertEndChild(doc_.NewDeclaration("xml version=\"1.0\" encoding=\"UTF-8\""));
        auto* root = add(&doc_, "fmiModelDescription");
        root->SetAttribute("fmiVersion", fmi3_ ? "3.0" : "2.0");
        root->SetAttribute("modelName", info_.modelName.c_str());
        root->SetAttribute(fmi3_ ? "instantiationToken" : "guid", info_.guid.c_str());
        if (!info_.description.empty()) root->SetAttribute("description", info_.description.c_str());
        root->SetAttribute("version", info_.version.c_str());
        root->SetAttribute("generationTool", "avcosim");
        root->SetAttribute("variableNamingConvention", "flat");
        if (!fmi3_) root->SetAttribute("numberOfEventIndicators", 0);
        coSimulation(root);
        unitDefinitions(root);
        logCategories(root);
        defaultExperiment(root);
        modelVariables(root);
        modelStructure(root);
        tinyxml2::XMLPrinter printer;
        doc_.Print(&printer);
        return printer.CStr();
    }

private:
    tinyxml2::XMLElement* add(tinyxml2::XMLNode* parent, const char* name) {
        return parent->InsertEndChild(doc_.NewElement(name))->ToElement();
    }

    void coSimulation(tinyxml2::XMLElement* root) {
        auto* cs = add(root, "CoSimulation");
        cs->SetAttribute("modelIdentifier", info_.modelIdentifier.c_str());
        cs->SetAttribute("needsExecutionTool", "false");
        cs->SetAttribute("canHandleVariableCommunicationStepSize", flag(info_.canHandleVariableCommunicationStepSize));
        if (fmi3_) {
            cs->SetAttribute("canBeInstantiatedOnlyOncePerProcess", "false");
            cs->SetAttribute("canGetAndSetFMUState", flag(info_.canGetAndSetFMUstate));
            cs->SetAttribute("canSerializeFMUState", flag(info_.canSerializeFMUstate));
            cs->SetAttribute("providesDirectionalDerivatives", "false");
            cs->SetAttribute("providesAdjointDerivatives", "false");
            cs->SetAttribute("providesPerElementDependencies", "false");
            cs->SetAttribute("maxOutputDerivativeOrder", 0);
            cs->SetAttribute("providesIntermediateUpdate", "false");
            cs->SetAttribute("mightReturnEarlyFromDoStep", "false");
            cs->SetAttribute("canReturnEarlyAfterIntermediateUpdate", "false");
            cs->SetAttribute("hasEventMode", "false");
            cs->SetAttribute("providesEvaluateDiscreteStates", "false");
            return;
        }
        cs->SetAttribute("canInterpolateInputs", "false");
        cs->SetAttribute("maxOutputDerivativeOrder", 0);
        cs->SetAttribute("canRunAsynchronuously", "false");
        cs->SetAttribute("canBeInstantiatedOnlyOncePerProcess", "false");
        // The layer allocates with new/delete, never through the importer's callbacks.
        cs->SetAttribute("canNotUseMemoryManagementFunctions", "true");
        cs->SetAttribute("canGetAndSetFMUstate", flag(info_.canGetAndSetFMUstate));
        cs->SetAttribute("canSerializeFMUstate", flag(info_.canSerializeFMUstate));
        cs->SetAttribute("providesDirectionalDerivative", "false");
    }

    void unitDefinitions(tinyxml2::XMLElement* root) {
        if (info_.units.empty()) return;
        auto* definitions = add(root, "UnitDefinitions");
        for (const UnitDefinition& u : info_.units) {
            auto* unit = add(definitions, "Unit");
            unit->SetAttribute("name", u.name.c_str());
            auto* base = add(unit, "BaseUnit");
            const std::pair<const char*, int> exponents[] = {{"kg", u.kg}, {"m", u.m},     {"s", u.s},   {"A", u.A},
                                                             {"K", u.K},   {"mol", u.mol}, {"cd", u.cd}, {"rad", u.rad}};
            for (const auto& [name, exponent] : exponents)
                if (exponent != 0) base->SetAttribute(name, exponent);
        }
    }

    void logCategories(tinyxml2::XMLElement* root) {
        auto* categories = add(root, "LogCategories");
        for (const std::string& name : fmi::logCategories(info_)) add(categories, "Category")->SetAttribute("name", name.c_str());
    }

    void defaultExperiment(tinyxml2::XMLElement* root) {
        const DefaultExperiment& e = info_.defaultExperiment;
        auto* experiment = add(root, "DefaultExperiment");
        experiment->SetAttribute("startTime", shortest(e.startTime).c_str());
        experiment->SetAttribute("stopTime", shortest(e.stopTime).c_str());
        if (e.tolerance > 0.0) experiment->SetAttribute("tolerance", shortest(e.tolerance).c_str());
        experiment->SetAttribute("stepSize", shortest(e.stepSize).c_str());
    }

    void modelVariables(tinyxml2::XMLElement* root) {
        auto* list = add(root, "ModelVariables");
        for (const Variable& v : variables_) {
            // FMI 2.0: <ScalarVariable ...><Real .../></ScalarVariable>; FMI 3.0: <Float64 .../>.
            const std::string typeName(toString(v.type, fmi3_ ? FmiVersion::fmi3 : FmiVersion::fmi2));
            auto* element = add(list, fmi3_ ? typeName.c_str() : "ScalarVariable");
            element->SetAttribute("name", v.spec.name.c_str());
            element->SetAttribute("valueReference", v.valueReference);
            if (!v.spec.description.empty()) element->SetAttribute("description", v.spec.description.c_str());
            element->SetAttribute("causality", std::string(toString(v.spec.causality)).c_str());
            element->SetAttribute("variability", std::string(toString(v.spec.variability)).c_str());
            if (v.spec.initial != Initial::none) element->SetAttribute("initial", std::string(toString(v.spec.initial)).c_str());
            auto* type = fmi3_ ? element : add(element, typeName.c_str());
            if (!v.spec.unit.empty()) type->SetAttribute("unit", v.spec.unit.c_str());
            if (!hasStart(v.spec)) continue;
            if (fmi3_ && v.type == Type::String)
                add(element, "Start")->SetAttribute("value", startText(v).c_str());
            else
                type->SetAttribute("start", startText(v).c_str());
        }
    }

    // How ModelStructure refers to a variable: FMI 2.0 by its 1-based position in
    // ModelVariables, FMI 3.0 by its value reference.
    std::size_t reference(const std::string& name) const {
        const auto it = std::find_if(variables_.begin(), variables_.end(), [&](const Variable& v) { return v.spec.name == name; });
        return fmi3_ ? it->valueReference : static_cast<std::size_t>(it - variables_.begin()) + 1;
    }

    void modelStructure(tinyxml2::XMLElement* root) {
        auto* structure = add(root, "ModelStructure");
        const char* key = fmi3_ ? "valueReference" : "index";
        tinyxml2::XMLElement* outputs = fmi3_ ? structure : nullptr;
        for (const Variable& v : variables_) {
            if (v.spec.causality != Causality::output) continue;
            if (outputs == nullptr) outputs = add(structure, "Outputs");
            auto* unknown = add(outputs, fmi3_ ? "Output" : "Unknown");
            unknown->SetAttribute(key, static_cast<unsigned>(reference(v.spec.name)));
            std::vector<std::size_t> dependencies;
            for (const std::string& input : v.spec.dependsOn) dependencies.push_back(reference(input));
            std::sort(dependencies.begin(), dependencies.end());
            std::string list;
            for (const std::size_t d : dependencies) {
                if (!list.empty()) list += ' ';
                list += std::to_string(d);
            }
            // An empty list states "no direct feedthrough"; leaving it out would mean "depends on all".
            // The inputs are the knowns that matter at a communication point; parameters and the
            // time enter through the unit's states, as the Reference FMUs list them.
            unknown->SetAttribute("dependencies", list.c_str());
        }
        // Outputs computed at initialization and calculated parameters (FMI 2.0 §2.2.8, FMI 3.0
        // §2.4.8). Their dependencies are not declared, which both read as "may depend on all".
        tinyxml2::XMLElement* initial = fmi3_ ? structure : nullptr;
        for (const Variable& v : variables_) {
            const Initial i = effectiveInitial(v.spec);
            const bool listed = (v.spec.causality == Causality::output && (i == Initial::approx || i == Initial::calculated)) ||
                                v.spec.causality == Causality::calculatedParameter;
            if (!listed) continue;
            if (initial == nullptr) initial = add(structure, "InitialUnknowns");
            add(initial, fmi3_ ? "InitialUnknown" : "Unknown")->SetAttribute(key, static_cast<unsigned>(reference(v.spec.name)));
        }
    }

    const UnitInfo& info_;
    const std::vector<Variable>& variables_;
    const bool fmi3_;
    tinyxml2::XMLDocument doc_;
};

}  // namespace

std::string modelDescriptionXml(const UnitInfo& info, const Registry& registry, FmiVersion version) {
    checkRegistration(info, registry);
    return Writer(info, registry, version).text();
}

}  // namespace avcosim::fmi
