#include "model_description.hpp"

#include <charconv>
#include <set>
#include <tinyxml2.h>

#include "import_error.hpp"

namespace avcosim::importer {

namespace {

std::string attribute(const tinyxml2::XMLElement& e, const char* name, const char* fallback = "") {
    const char* value = e.Attribute(name);
    return value != nullptr ? value : fallback;
}

bool flag(const tinyxml2::XMLElement& e, const char* name) {
    const std::string v = attribute(e, name, "false");
    return v == "true" || v == "1";
}

std::optional<double> number(const tinyxml2::XMLElement* e, const char* name, const std::string& where) {
    if (e == nullptr || e->Attribute(name) == nullptr) return std::nullopt;
    const std::string text = e->Attribute(name);
    double value = 0;
    const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
    if (result.ec != std::errc{} || result.ptr != text.data() + text.size())
        throw ImportError(where + ": DefaultExperiment " + name + "=\"" + text + "\" is not a number");
    return value;
}

// The standard's default for `initial` (FMI 2.0 §2.2.7) when the attribute is absent.
std::string defaultInitial(const std::string& causality, const std::string& variability) {
    if (causality == "input" || causality == "independent") return "";
    if (variability == "constant" || causality == "parameter") return "exact";
    return "calculated";
}

VarType typeOf(std::string_view element, const std::string& where) {
    if (element == "Real") return VarType::Real;
    if (element == "Integer") return VarType::Integer;
    if (element == "Boolean") return VarType::Boolean;
    if (element == "String") return VarType::String;
    if (element == "Enumeration") return VarType::Enumeration;
    throw ImportError(where + ": unknown type element <" + std::string(element) + ">");
}

ModelVariable readVariable(const tinyxml2::XMLElement& sv, const std::string& file) {
    ModelVariable v;
    v.name = attribute(sv, "name");
    const std::string where = file + ": ScalarVariable '" + v.name + "'";
    if (v.name.empty()) throw ImportError(file + ": a ScalarVariable has no name");
    if (sv.QueryUnsignedAttribute("valueReference", &v.valueReference) != tinyxml2::XML_SUCCESS)
        throw ImportError(where + " has no valid valueReference");
    v.causality = attribute(sv, "causality", "local");
    v.variability = attribute(sv, "variability", "continuous");
    v.initial = sv.Attribute("initial") != nullptr ? attribute(sv, "initial") : defaultInitial(v.causality, v.variability);
    v.description = attribute(sv, "description");
    const tinyxml2::XMLElement* type = sv.FirstChildElement();
    if (type == nullptr) throw ImportError(where + " has no type element");
    v.type = typeOf(type->Name(), where);
    if (const char* start = type->Attribute("start")) v.start = start;
    v.unit = attribute(*type, "unit");
    return v;
}

}  // namespace

std::string_view toString(VarType type) {
    switch (type) {
    case VarType::Real: return "Real";
    case VarType::Integer: return "Integer";
    case VarType::Boolean: return "Boolean";
    case VarType::String: return "String";
    case VarType::Enumeration: return "Enumeration";
    }
    return "?";
}

const ModelVariable* ModelDescription::find(std::string_view name) const {
    for (const ModelVariable& v : variables)
        if (v.name == name) return &v;
    return nullptr;
}

const ModelVariable& ModelDescription::at(std::string_view name) const {
    if (const ModelVariable* v = find(name)) return *v;
    throw ImportError("model '" + modelName + "' has no variable '" + std::string(name) + "'");
}

ModelDescription parseModelDescription(const std::filesystem::path& xml) {
    const std::string file = xml.string();
    tinyxml2::XMLDocument doc;
    if (doc.LoadFile(file.c_str()) != tinyxml2::XML_SUCCESS)
        throw ImportError(file + ": cannot read model description: " + (doc.ErrorStr() ? doc.ErrorStr() : "?"));
    const tinyxml2::XMLElement* root = doc.RootElement();
    if (root == nullptr || std::string_view(root->Name()) != "fmiModelDescription")
        throw ImportError(file + ": root element is not fmiModelDescription");
    ModelDescription md;
    md.fmiVersion = attribute(*root, "fmiVersion");
    if (md.fmiVersion.rfind("2.", 0) != 0)
        throw ImportError(file + ": fmiVersion \"" + md.fmiVersion + "\" is not FMI 2.0");
    md.modelName = attribute(*root, "modelName");
    md.guid = attribute(*root, "guid");
    const tinyxml2::XMLElement* cs = root->FirstChildElement("CoSimulation");
    if (cs == nullptr) throw ImportError(file + ": no CoSimulation element (only Co-Simulation FMUs are supported)");
    md.modelIdentifier = attribute(*cs, "modelIdentifier");
    if (md.modelIdentifier.empty()) throw ImportError(file + ": CoSimulation has no modelIdentifier");
    md.canHandleVariableCommunicationStepSize = flag(*cs, "canHandleVariableCommunicationStepSize");
    md.canGetAndSetFMUstate = flag(*cs, "canGetAndSetFMUstate");
    md.canSerializeFMUstate = flag(*cs, "canSerializeFMUstate");

    const tinyxml2::XMLElement* experiment = root->FirstChildElement("DefaultExperiment");
    md.startTime = number(experiment, "startTime", file);
    md.stopTime = number(experiment, "stopTime", file);
    md.stepSize = number(experiment, "stepSize", file);
    md.tolerance = number(experiment, "tolerance", file);

    if (const auto* categories = root->FirstChildElement("LogCategories"))
        for (const auto* c = categories->FirstChildElement("Category"); c; c = c->NextSiblingElement("Category"))
            md.logCategories.push_back(attribute(*c, "name"));

    std::set<std::string> names;
    if (const auto* list = root->FirstChildElement("ModelVariables"))
        for (const auto* sv = list->FirstChildElement("ScalarVariable"); sv; sv = sv->NextSiblingElement("ScalarVariable")) {
            ModelVariable v = readVariable(*sv, file);
            if (!names.insert(v.name).second) throw ImportError(file + ": variable '" + v.name + "' is declared twice");
            md.variables.push_back(std::move(v));
        }
    return md;
}

}  // namespace avcosim::importer
