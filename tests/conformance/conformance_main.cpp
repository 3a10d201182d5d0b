// conformance <unit.fmu> [NAME=VALUE...] [gtest flags]: the FMU is FMI 2.0 or 3.0, as its model
// description says; the checks of the other version's calls are filtered out.
#include <iostream>

#include "tests/conformance/conformance_fixture.hpp"
#include "tests/conformance/start_arguments.hpp"

namespace {

// Adds a negative pattern to whatever --gtest_filter the caller gave.
void exclude(const std::string& pattern) {
    std::string filter = ::testing::GTEST_FLAG(filter);
    filter += filter.find('-') == std::string::npos ? "-" + pattern : ":" + pattern;
    ::testing::GTEST_FLAG(filter) = filter;
}

}  // namespace

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    if (argc < 2) {
        std::cerr << "usage: " << argv[0] << " <unit.fmu> [NAME=VALUE...]\n";
        return 2;
    }
    auto& options = avcosim::conformance::suiteOptions();
    if (const auto bad = avcosim::conformance::parseStarts(argc, argv, 2, options.starts)) {
        std::cerr << argv[0] << ": start value '" << *bad << "' is not NAME=VALUE\n";
        return 2;
    }
    try {
        options.fmu = avcosim::conformance::TestedFmu::load(argv[1]);
    } catch (const std::exception& e) {
        std::cerr << argv[0] << ": " << e.what() << "\n";
        return 1;
    }
    exclude(options.fmu->description().fmiVersion == 2 ? "Fmi3Calls.*" : "Fmi2Calls.*");
    return RUN_ALL_TESTS();
}
