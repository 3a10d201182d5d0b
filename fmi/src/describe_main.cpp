// <ModelIdentifier>_describe: prints, writes or checks a unit's modelDescription.xml.
//   <id>_describe [--fmi3]                 print the generated description (FMI 2.0, or 3.0)
//   <id>_describe [--fmi3] --write FILE    write it to FILE
//   <id>_describe [--fmi3] --check FILE    compare FILE with it; list every difference, exit 1 if any
#include <fstream>
#include <iostream>
#include <sstream>

#include "fmi/model_description.hpp"
#include "fmi/variable_rules.hpp"

namespace {

using avcosim::fmi::FmiVersion;

std::string generate(FmiVersion version) {
    const avcosim::fmi::UnitInfo info = avcosimUnitInfo();
    const std::unique_ptr<avcosim::fmi::Unit> unit = avcosimMakeUnit();
    if (!unit) throw avcosim::fmi::UnitError("avcosimMakeUnit() returned no unit");
    double time = info.defaultExperiment.startTime;
    const avcosim::fmi::Registry registry = avcosim::fmi::exposedVariables(*unit, version, time);
    return avcosim::fmi::modelDescriptionXml(info, registry, version);
}

int usage(const char* program) {
    std::cerr << "usage: " << program << " [--fmi3] [--write FILE | --check FILE]\n";
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        int first = 1;
        FmiVersion version = FmiVersion::fmi2;
        if (argc > 1 && std::string(argv[1]) == "--fmi3") {
            version = FmiVersion::fmi3;
            first = 2;
        }
        if (argc == first) {
            std::cout << generate(version);
            return 0;
        }
        if (argc != first + 2) return usage(argv[0]);
        const std::string mode = argv[first];
        const std::string file = argv[first + 1];
        if (mode == "--write") {
            std::ofstream out(file, std::ios::binary);
            out << generate(version);
            if (!out) throw std::runtime_error("cannot write " + file);
            return 0;
        }
        if (mode != "--check") return usage(argv[0]);
        std::ifstream in(file, std::ios::binary);
        if (!in) throw std::runtime_error("cannot read " + file + " (build the target update_model_descriptions to create it)");
        std::stringstream checkedIn;
        checkedIn << in.rdbuf();
        const auto differences = avcosim::fmi::compareModelDescriptions(checkedIn.str(), generate(version));
        for (const auto& d : differences) std::cout << file << ": " << d << "\n";
        if (differences.empty()) return 0;
        std::cout << differences.size()
                  << " difference(s); if the code is right, build the target update_model_descriptions\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << argv[0] << ": " << e.what() << "\n";
        return 1;
    }
}
