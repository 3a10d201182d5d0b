#include "master/system/system_description.hpp"

#include <cstdio>

namespace avcosim::master {

std::string parameterText(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", value);
    return text;
}

std::string ssdTypeName(SsdType type) {
    switch (type) {
        case SsdType::Real: return "Real";
        case SsdType::Integer: return "Integer";
        case SsdType::Boolean: return "Boolean";
        case SsdType::String: return "String";
        case SsdType::Enumeration: return "Enumeration";
    }
    return "unknown";
}

const SsdConnector* SsdComponent::findConnector(const std::string& connectorName) const {
    for (const auto& c : connectors)
        if (c.name == connectorName) return &c;
    return nullptr;
}

std::string SsdConnection::text() const {
    return startElement + "." + startConnector + " -> " + endElement + "." + endConnector;
}

const SsdComponent* SystemDescription::findComponent(const std::string& componentName) const {
    for (const auto& c : components)
        if (c.name == componentName) return &c;
    return nullptr;
}

std::filesystem::path SystemDescription::sourcePath(const SsdComponent& component) const {
    std::string source = component.source;
    // SSP sources are URIs; plain relative references and file: URIs are what FMU-only systems use.
    for (const std::string prefix : {"file://", "file:"})
        if (source.rfind(prefix, 0) == 0) {
            source.erase(0, prefix.size());
            break;
        }
    const std::filesystem::path p(source);
    return p.is_absolute() ? p : folder / p;
}

}  // namespace avcosim::master
