// conformance <unit.fmu> [NAME=VALUE...] [gtest flags]
#include <iostream>

#include "conformance_fixture.hpp"

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    if (argc < 2) {
        std::cerr << "usage: " << argv[0] << " <unit.fmu> [NAME=VALUE...]\n";
        return 2;
    }
    auto& options = avcosim::conformance::suiteOptions();
    for (int i = 2; i < argc; ++i) {
        const std::string arg = argv[i];
        const auto eq = arg.find('=');
        if (eq == std::string::npos || eq == 0) {
            std::cerr << argv[0] << ": start value '" << arg << "' is not NAME=VALUE\n";
            return 2;
        }
        options.starts.emplace_back(arg.substr(0, eq), arg.substr(eq + 1));
    }
    try {
        options.fmu = avcosim::importer::Fmu::load(argv[1]);
    } catch (const std::exception& e) {
        std::cerr << argv[0] << ": " << e.what() << "\n";
        return 1;
    }
    return RUN_ALL_TESTS();
}
