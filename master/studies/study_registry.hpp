// The named comparisons `avcosim study NAME` runs. Each writes into its own folder DIR/NAME/:
// the CSV of every run it scores, metrics.json, report.md and plots.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace avcosim::master {

struct StudyEntry {
    std::string name;
    std::string summary;
    void (*run)(const std::filesystem::path& folder);  // folder exists and is empty of old results
};

const std::vector<StudyEntry>& studies();

// Runs the study into outputRoot/name/ and returns that folder. Throws std::invalid_argument
// listing the known studies for an unknown name.
std::filesystem::path runStudy(const std::string& name, const std::filesystem::path& outputRoot);

}  // namespace avcosim::master
