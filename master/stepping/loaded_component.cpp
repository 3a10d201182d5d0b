#include "master/stepping/loaded_component.hpp"

#include <stdexcept>

namespace avcosim::master {

const importer::ModelVariable& LoadedComponent::variable(const std::string& variableName,
                                                         const std::string& context) const {
    if (const auto* v = description().find(variableName)) return *v;
    throw std::runtime_error(context + ": component '" + name + "' has no variable '" + variableName + "'");
}

SsdType ssdTypeOf(importer::VarType type) {
    switch (type) {
        case importer::VarType::Real: return SsdType::Real;
        case importer::VarType::Integer: return SsdType::Integer;
        case importer::VarType::Boolean: return SsdType::Boolean;
        case importer::VarType::String: return SsdType::String;
        case importer::VarType::Enumeration: return SsdType::Enumeration;
    }
    return SsdType::Real;
}

namespace {

void applyParameter(LoadedComponent& c, const SsdParameter& p) {
    const std::string context = "start value " + c.name + "." + p.name;
    const importer::ModelVariable& v = c.variable(p.name, context);
    const SsdType actual = ssdTypeOf(v.type);
    if (p.type && *p.type != actual)
        throw std::runtime_error(context + ": the value is " + ssdTypeName(*p.type) + ", the variable is " +
                                 ssdTypeName(actual));
    c.instance->setStart(p.name, p.value);
}

}  // namespace

std::vector<LoadedComponent> loadComponents(const SystemDescription& system) {
    std::vector<LoadedComponent> loaded;
    loaded.reserve(system.components.size());
    for (const auto& component : system.components) {
        const auto path = system.sourcePath(component);
        LoadedComponent c;
        c.name = component.name;
        if (!std::filesystem::exists(path))
            throw std::runtime_error("component '" + component.name + "': FMU not found: " + path.string());
        try {
            c.fmu = importer::Fmu::load(path);
        } catch (const std::exception& e) {
            throw std::runtime_error("component '" + component.name + "': cannot load " + path.string() + ": " +
                                     e.what());
        }
        c.instance = std::make_unique<importer::Instance>(c.fmu, component.name);
        for (const auto& p : component.parameters) applyParameter(c, p);
        loaded.push_back(std::move(c));
    }
    return loaded;
}

}  // namespace avcosim::master
