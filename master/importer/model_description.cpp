#include "master/importer/model_description.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <set>
#include <tinyxml2.h>

#include "master/importer/import_error.hpp"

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

// A whitespace-separated list of 1-based indices, as ModelStructure and `derivative` write them,
// turned 0-based and checked against the number of variables.
std::vector<std::size_t> indexList(const char* text, std::size_t variableCount, const std::string& where) {
    std::vector<std::size_t> indices;
    const std::string_view list = text != nullptr ? text : "";
    std::size_t pos = 0;
    while (pos < list.size()) {
        if (std::isspace(static_cast<unsigned char>(list[pos]))) {
            ++pos;
            continue;
        }
        std::size_t index = 0;
        const auto r = std::from_chars(list.data() + pos, list.data() + list.size(), index);
        if (r.ec != std::errc{} || index == 0 || index > variableCount ||
            (r.ptr != list.data() + list.size() && !std::isspace(static_cast<unsigned char>(*r.ptr))))
            throw ImportError(where + ": \"" + std::string(list) + "\" is not a list of variable indices 1.." +
                              std::to_string(variableCount));
        indices.push_back(index - 1);
        pos = static_cast<std::size_t>(r.ptr - list.data());
    }
    return indices;
}

std::vector<std::string> wordList(const char* text) {
    std::vector<std::string> words;
    std::string word;
    for (const char* c = text != nullptr ? text : ""; *c != '\0'; ++c) {
        if (!std::isspace(static_cast<unsigned char>(*c))) {
            word += *c;
        } else if (!word.empty()) {
            words.push_back(std::move(word));
            word.clear();
        }
    }
    if (!word.empty()) words.push_back(std::move(word));
    return words;
}

SimpleType readSimpleType(const tinyxml2::XMLElement& st, const std::string& file) {
    SimpleType t;
    t.name = attribute(st, "name");
    const std::string where = file + ": SimpleType '" + t.name + "'";
    if (t.name.empty()) throw ImportError(file + ": a SimpleType has no name");
    const tinyxml2::XMLElement* type = st.FirstChildElement();
    if (type == nullptr) throw ImportError(where + " has no type element");
    t.type = typeOf(type->Name(), where);
    t.unit = attribute(*type, "unit");
    for (const auto* item = type->FirstChildElement("Item"); item; item = item->NextSiblingElement("Item")) {
        EnumerationItem e;
        e.name = attribute(*item, "name");
        if (e.name.empty() || item->QueryIntAttribute("value", &e.value) != tinyxml2::XML_SUCCESS)
            throw ImportError(where + ": an enumeration Item needs a name and an integer value");
        t.items.push_back(std::move(e));
    }
    return t;
}

ModelVariable readVariable(const tinyxml2::XMLElement& sv, const ModelDescription& md, const std::string& file) {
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
    v.declaredType = attribute(*type, "declaredType");
    const SimpleType* declared = nullptr;
    if (!v.declaredType.empty()) {
        declared = md.findType(v.declaredType);
        if (declared == nullptr || declared->type != v.type)
            throw ImportError(where + ": declaredType '" + v.declaredType + "' is not a " +
                              std::string(toString(v.type)) + " SimpleType of TypeDefinitions");
    } else if (v.type == VarType::Enumeration) {
        throw ImportError(where + ": an Enumeration variable needs a declaredType");
    }
    v.unit = attribute(*type, "unit", declared != nullptr ? declared->unit.c_str() : "");
    return v;
}

void readDerivatives(const tinyxml2::XMLElement& list, ModelDescription& md, const std::string& file) {
    std::size_t i = 0;
    for (const auto* sv = list.FirstChildElement("ScalarVariable"); sv; sv = sv->NextSiblingElement("ScalarVariable"), ++i) {
        const tinyxml2::XMLElement* real = sv->FirstChildElement("Real");
        if (real == nullptr || real->Attribute("derivative") == nullptr) continue;
        const auto of = indexList(real->Attribute("derivative"), md.variables.size(),
                                  file + ": derivative of '" + md.variables[i].name + "'");
        if (of.size() != 1) throw ImportError(file + ": derivative of '" + md.variables[i].name + "' names no single variable");
        md.variables[i].derivativeOf = of.front();
    }
}

void readOutputDependencies(const tinyxml2::XMLElement& outputs, ModelDescription& md, const std::string& file) {
    const std::size_t n = md.variables.size();
    for (const auto* u = outputs.FirstChildElement("Unknown"); u; u = u->NextSiblingElement("Unknown")) {
        const auto index = indexList(u->Attribute("index"), n, file + ": ModelStructure/Outputs index");
        if (index.size() != 1) throw ImportError(file + ": ModelStructure/Outputs Unknown without a single index");
        ModelVariable& output = md.variables[index.front()];
        const std::string where = file + ": ModelStructure/Outputs entry of '" + output.name + "'";
        if (output.causality != "output") throw ImportError(where + ": the variable is not an output");
        if (u->Attribute("dependencies") == nullptr) {
            if (u->Attribute("dependenciesKind") != nullptr)
                throw ImportError(where + ": dependenciesKind without dependencies");
            continue;
        }
        output.dependencies = indexList(u->Attribute("dependencies"), n, where + ", dependencies");
        output.dependenciesKind = wordList(u->Attribute("dependenciesKind"));
        if (u->Attribute("dependenciesKind") != nullptr && output.dependenciesKind.size() != output.dependencies->size())
            throw ImportError(where + ": " + std::to_string(output.dependenciesKind.size()) + " dependenciesKind for " +
                              std::to_string(output.dependencies->size()) + " dependencies");
    }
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

const SimpleType* ModelDescription::findType(std::string_view name) const {
    for (const SimpleType& t : typeDefinitions)
        if (t.name == name) return &t;
    return nullptr;
}

bool ModelDescription::dependsDirectly(const ModelVariable& output, std::size_t inputIndex) const {
    if (!output.dependencies) return true;
    const auto& d = *output.dependencies;
    return std::find(d.begin(), d.end(), inputIndex) != d.end();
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
    md.variableNamingConvention = attribute(*root, "variableNamingConvention", "flat");
    const tinyxml2::XMLElement* cs = root->FirstChildElement("CoSimulation");
    if (cs == nullptr) throw ImportError(file + ": no CoSimulation element (only Co-Simulation FMUs are supported)");
    md.modelIdentifier = attribute(*cs, "modelIdentifier");
    if (md.modelIdentifier.empty()) throw ImportError(file + ": CoSimulation has no modelIdentifier");
    md.canHandleVariableCommunicationStepSize = flag(*cs, "canHandleVariableCommunicationStepSize");
    md.canGetAndSetFMUstate = flag(*cs, "canGetAndSetFMUstate");
    md.canSerializeFMUstate = flag(*cs, "canSerializeFMUstate");
    md.canInterpolateInputs = flag(*cs, "canInterpolateInputs");
    md.providesDirectionalDerivative = flag(*cs, "providesDirectionalDerivative");
    md.canRunAsynchronuously = flag(*cs, "canRunAsynchronuously");
    if (cs->Attribute("maxOutputDerivativeOrder") != nullptr &&
        cs->QueryIntAttribute("maxOutputDerivativeOrder", &md.maxOutputDerivativeOrder) != tinyxml2::XML_SUCCESS)
        throw ImportError(file + ": maxOutputDerivativeOrder is not an integer");

    const tinyxml2::XMLElement* experiment = root->FirstChildElement("DefaultExperiment");
    md.startTime = number(experiment, "startTime", file);
    md.stopTime = number(experiment, "stopTime", file);
    md.stepSize = number(experiment, "stepSize", file);
    md.tolerance = number(experiment, "tolerance", file);

    if (const auto* categories = root->FirstChildElement("LogCategories"))
        for (const auto* c = categories->FirstChildElement("Category"); c; c = c->NextSiblingElement("Category"))
            md.logCategories.push_back(attribute(*c, "name"));

    if (const auto* types = root->FirstChildElement("TypeDefinitions"))
        for (const auto* st = types->FirstChildElement("SimpleType"); st; st = st->NextSiblingElement("SimpleType")) {
            SimpleType t = readSimpleType(*st, file);
            if (md.findType(t.name) != nullptr) throw ImportError(file + ": SimpleType '" + t.name + "' is declared twice");
            md.typeDefinitions.push_back(std::move(t));
        }

    std::set<std::string> names;
    if (const auto* list = root->FirstChildElement("ModelVariables")) {
        for (const auto* sv = list->FirstChildElement("ScalarVariable"); sv; sv = sv->NextSiblingElement("ScalarVariable")) {
            ModelVariable v = readVariable(*sv, md, file);
            if (!names.insert(v.name).second) throw ImportError(file + ": variable '" + v.name + "' is declared twice");
            md.variables.push_back(std::move(v));
        }
        readDerivatives(*list, md, file);
    }
    if (const auto* structure = root->FirstChildElement("ModelStructure"))
        if (const auto* outputs = structure->FirstChildElement("Outputs")) readOutputDependencies(*outputs, md, file);
    return md;
}

}  // namespace avcosim::importer
