// One component of a system, loaded: its FMU (unpacked, library open), its instance, and
// look-ups of its variables that fail with the component's name in the message.
#pragma once

#include "master/system/system_description.hpp"

#include "master/importer/fmu.hpp"
#include "master/importer/instance.hpp"

#include <memory>
#include <string>
#include <vector>

namespace avcosim::master {

struct LoadedComponent {
    std::string name;
    std::shared_ptr<importer::Fmu> fmu;
    std::unique_ptr<importer::Instance> instance;

    const importer::ModelDescription& description() const { return fmu->description(); }
    // Throws std::runtime_error "<context>: component '<name>' has no variable '<variable>'".
    const importer::ModelVariable& variable(const std::string& variableName, const std::string& context) const;
};

// Loads every component's FMU (sources relative to the system's folder), instantiates it under
// the component's name and sets the bound parameter values as start values. Errors name the
// component, the file and the parameter.
std::vector<LoadedComponent> loadComponents(const SystemDescription& system);

// "Real", "Integer", ... of an importer variable type, for messages and type checks.
SsdType ssdTypeOf(importer::VarType type);

}  // namespace avcosim::master
