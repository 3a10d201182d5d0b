#include "master/system/ssd_writer.hpp"

#include "master/system/ssd_error.hpp"

#include <tinyxml2.h>

#include <string>

namespace avcosim::master {

namespace {

using tinyxml2::XMLElement;

const char* kindName(ConnectorKind kind) {
    switch (kind) {
        case ConnectorKind::Input: return "input";
        case ConnectorKind::Output: return "output";
        case ConnectorKind::Parameter: return "parameter";
        case ConnectorKind::CalculatedParameter: return "calculatedParameter";
        case ConnectorKind::Inout: return "inout";
    }
    return "input";
}

XMLElement* add(XMLElement* parent, const std::string& name) {
    return parent->InsertNewChildElement(name.c_str());
}

void writeParameters(XMLElement* component, const SsdComponent& c) {
    if (c.parameters.empty()) return;
    XMLElement* set = add(add(add(add(component, "ssd:ParameterBindings"), "ssd:ParameterBinding"),
                              "ssd:ParameterValues"),
                          "ssv:ParameterSet");
    set->SetAttribute("version", "1.0");
    set->SetAttribute("name", (c.name + "_parameters").c_str());
    XMLElement* parameters = add(set, "ssv:Parameters");
    for (const auto& p : c.parameters) {
        XMLElement* parameter = add(parameters, "ssv:Parameter");
        parameter->SetAttribute("name", p.name.c_str());
        if (!p.type) throw SsdError("parameter '" + c.name + "." + p.name + "' has no type to write");
        add(parameter, "ssv:" + ssdTypeName(*p.type))->SetAttribute("value", p.value.c_str());
    }
}

}  // namespace

void writeSystemDescription(const SystemDescription& system, const std::filesystem::path& ssdFile) {
    tinyxml2::XMLDocument doc;
    doc.InsertEndChild(doc.NewDeclaration());
    XMLElement* root = doc.NewElement("ssd:SystemStructureDescription");
    doc.InsertEndChild(root);
    root->SetAttribute("xmlns:ssc", "http://ssp-standard.org/SSP1/SystemStructureCommon");
    root->SetAttribute("xmlns:ssd", "http://ssp-standard.org/SSP1/SystemStructureDescription");
    root->SetAttribute("xmlns:ssv", "http://ssp-standard.org/SSP1/SystemStructureParameterValues");
    root->SetAttribute("version", "1.0");
    root->SetAttribute("name", system.name.c_str());

    XMLElement* sys = add(root, "ssd:System");
    sys->SetAttribute("name", system.name.c_str());
    XMLElement* elements = add(sys, "ssd:Elements");
    for (const auto& c : system.components) {
        XMLElement* component = add(elements, "ssd:Component");
        component->SetAttribute("name", c.name.c_str());
        component->SetAttribute("type", "application/x-fmu-sharedlibrary");
        component->SetAttribute("source", c.source.c_str());
        if (!c.connectors.empty()) {
            XMLElement* connectors = add(component, "ssd:Connectors");
            for (const auto& k : c.connectors) {
                XMLElement* connector = add(connectors, "ssd:Connector");
                connector->SetAttribute("name", k.name.c_str());
                connector->SetAttribute("kind", kindName(k.kind));
                if (k.type) add(connector, "ssc:" + ssdTypeName(*k.type));
            }
        }
        writeParameters(component, c);
    }
    if (!system.connections.empty()) {
        XMLElement* connections = add(sys, "ssd:Connections");
        for (const auto& k : system.connections) {
            XMLElement* connection = add(connections, "ssd:Connection");
            connection->SetAttribute("startElement", k.startElement.c_str());
            connection->SetAttribute("startConnector", k.startConnector.c_str());
            connection->SetAttribute("endElement", k.endElement.c_str());
            connection->SetAttribute("endConnector", k.endConnector.c_str());
        }
    }
    const auto& experiment = system.defaultExperiment;
    if (experiment.startTime || experiment.stopTime) {
        XMLElement* e = add(root, "ssd:DefaultExperiment");
        if (experiment.startTime) e->SetAttribute("startTime", parameterText(*experiment.startTime).c_str());
        if (experiment.stopTime) e->SetAttribute("stopTime", parameterText(*experiment.stopTime).c_str());
    }
    if (doc.SaveFile(ssdFile.c_str()) != tinyxml2::XML_SUCCESS)
        throw SsdError(ssdFile.string() + ": cannot write: " + doc.ErrorStr());
}

}  // namespace avcosim::master
