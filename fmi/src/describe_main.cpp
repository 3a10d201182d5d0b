// <ModelIdentifier>_describe: prints, writes or checks a unit's modelDescription.xml.
//   <id>_describe                 print the generated description
//   <id>_describe --write FILE    write it to FILE
//   <id>_describe --check FILE    compare FILE with it; list every difference, exit 1 if any
#include <fstream>
#include <iostream>
#include <sstream>

#include "avcosim/fmi/model_description.hpp"

namespace {

std::string generate() {
    const avcosim::fmi::UnitInfo info = avcosimUnitInfo();
    const std::unique_ptr<avcosim::fmi::Unit> unit = avcosimMakeUnit();
    if (!unit) throw avcosim::fmi::UnitError("avcosimMakeUnit() returned no unit");
    avcosim::fmi::Registry registry;
    unit->declare(registry);
    return avcosim::fmi::modelDescriptionXml(info, registry);
}

int usage(const char* program) {
    std::cerr << "usage: " << program << " [--write FILE | --check FILE]\n";
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        if (argc == 1) {
            std::cout << generate();
            return 0;
        }
        if (argc != 3) return usage(argv[0]);
        const std::string mode = argv[1];
        const std::string file = argv[2];
        if (mode == "--write") {
            std::ofstream out(file, std::ios::binary);
            out << generate();
            if (!out) throw std::runtime_error("cannot write " + file);
            return 0;
        }
        if (mode != "--check") return usage(argv[0]);
        std::ifstream in(file, std::ios::binary);
        if (!in) throw std::runtime_error("cannot read " + file + " (build the target update_model_descriptions to create it)");
        std::stringstream checkedIn;
        checkedIn << in.rdbuf();
        const auto differences = avcosim::fmi::compareModelDescriptions(checkedIn.str(), generate());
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
