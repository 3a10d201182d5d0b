// avcosim-compare-metrics BEFORE AFTER [STUDY...]: compares BEFORE/<study>/metrics.json with
// AFTER/<study>/metrics.json for each named study (default: every study folder in BEFORE),
// numbers to 1e-12 relative, timings left out. Prints one line per study and every difference;
// exits 1 when a figure differs or a file is missing, 2 on bad arguments.
#include "tests/study_metrics/metrics_comparison.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>

namespace {

constexpr double kRelativeTolerance = 1e-12;

nlohmann::json readJson(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) throw std::runtime_error("cannot open " + file.string());
    try {
        return nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
        throw std::runtime_error(file.string() + ": " + e.what());
    }
}

std::vector<std::string> studiesIn(const std::filesystem::path& folder) {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(folder))
        if (std::filesystem::exists(entry.path() / "metrics.json")) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::cerr << "usage: " << argv[0] << " BEFORE_DIR AFTER_DIR [STUDY...]\n";
        return 2;
    }
    const std::filesystem::path before = argv[1], after = argv[2];
    try {
        std::vector<std::string> studies(argv + 3, argv + argc);
        if (studies.empty()) studies = studiesIn(before);
        if (studies.empty()) throw std::runtime_error("no <study>/metrics.json in " + before.string());
        bool same = true;
        for (const auto& study : studies) {
            const auto result = avcosim::study_metrics::compareMetrics(
                readJson(before / study / "metrics.json"), readJson(after / study / "metrics.json"), kRelativeTolerance);
            std::cout << study << ": " << result.compared << " values compared, " << result.timingsSkipped
                      << " timings left out, " << result.differences.size() << " differences\n";
            for (const auto& d : result.differences) std::cout << "  " << d << '\n';
            same = same && result.differences.empty();
        }
        std::cout << (same ? "all figures equal" : "figures differ") << " (relative tolerance " << kRelativeTolerance
                  << ")\n";
        return same ? 0 : 1;
    } catch (const std::exception& e) {
        std::cerr << argv[0] << ": error: " << e.what() << '\n';
        return 1;
    }
}
