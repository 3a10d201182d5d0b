// In-memory form of the subset of an SSP 1.0 System Structure Description (.ssd) the master
// runs: one system of FMU components, their connectors, the connections between them, parameter
// values bound inline (or from .ssv files) and the default experiment.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace avcosim::master {

// The SSP connector types (ssc:Real, ... in connectors; ssv:Real, ... in parameter sets).
enum class SsdType { Real, Integer, Boolean, String, Enumeration };
std::string ssdTypeName(SsdType type);

enum class ConnectorKind { Input, Output, Parameter, CalculatedParameter, Inout };

struct SsdConnector {
    std::string name;
    ConnectorKind kind = ConnectorKind::Input;
    std::optional<SsdType> type;  // absent when the connector gives no type element
};

// A value written as text, as in the file; the importer converts it to the variable's type.
struct SsdParameter {
    std::string name;
    std::optional<SsdType> type;  // absent: the variable's own type (a command-line --start)
    std::string value;
};

// A Real parameter value as SSD text, at full precision so that it reads back exactly.
std::string parameterText(double value);

struct SsdComponent {
    std::string name;
    std::string source;  // as written: a path relative to the .ssd's folder, or absolute
    std::vector<SsdConnector> connectors;
    std::vector<SsdParameter> parameters;  // names are the component's variable names

    const SsdConnector* findConnector(const std::string& connectorName) const;
};

struct SsdConnection {
    std::string startElement, startConnector;  // the output side
    std::string endElement, endConnector;      // the input side
    std::string text() const;  // "A.y -> B.u", for messages
};

struct SsdDefaultExperiment {
    std::optional<double> startTime;
    std::optional<double> stopTime;
};

struct SystemDescription {
    std::string name;             // the system's name
    std::filesystem::path folder; // sources are relative to it
    std::vector<SsdComponent> components;
    std::vector<SsdConnection> connections;
    SsdDefaultExperiment defaultExperiment;

    const SsdComponent* findComponent(const std::string& componentName) const;
    std::filesystem::path sourcePath(const SsdComponent& component) const;
};

}  // namespace avcosim::master
