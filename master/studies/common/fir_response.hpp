// Frequency-domain and tabular views of FIR responses for the studies' figures and files.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace avcosim::master {

// 20 log10 |sum_k h[k] e^(-j 2 pi f k / fs)| at each frequency (Hz).
std::vector<double> magnitudeDb(std::span<const double> taps, std::span<const double> frequenciesHz, double sampleRate);

// A CSV whose first column is named firstName; all columns as long as the first one (shorter
// series padded with 0). Throws std::runtime_error when the file cannot be written.
void writeColumns(const std::filesystem::path& file, const std::string& firstName, std::span<const double> first,
                  const std::vector<std::pair<std::string, std::vector<double>>>& columns);

}  // namespace avcosim::master
