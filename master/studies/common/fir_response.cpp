#include "master/studies/common/fir_response.hpp"

#include <cmath>
#include <complex>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <stdexcept>

namespace avcosim::master {

std::vector<double> magnitudeDb(std::span<const double> taps, std::span<const double> frequenciesHz,
                                double sampleRate) {
    std::vector<double> db;
    db.reserve(frequenciesHz.size());
    for (const double f : frequenciesHz) {
        const std::complex<double> step = std::polar(1.0, -2.0 * std::numbers::pi * f / sampleRate);
        std::complex<double> rotation = 1.0, sum = 0.0;
        for (const double h : taps) {
            sum += h * rotation;
            rotation *= step;
        }
        db.push_back(20.0 * std::log10(std::abs(sum)));
    }
    return db;
}

void writeColumns(const std::filesystem::path& file, const std::string& firstName, std::span<const double> first,
                  const std::vector<std::pair<std::string, std::vector<double>>>& columns) {
    std::ofstream out(file);
    if (!out) throw std::runtime_error("cannot write " + file.string());
    out << firstName;
    for (const auto& [name, values] : columns) out << ',' << name;
    out << '\n';
    char number[32];
    for (std::size_t i = 0; i < first.size(); ++i) {
        std::snprintf(number, sizeof number, "%.10g", first[i]);
        out << number;
        for (const auto& [name, values] : columns) {
            std::snprintf(number, sizeof number, "%.10g", i < values.size() ? values[i] : 0.0);
            out << ',' << number;
        }
        out << '\n';
    }
    if (!out) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace avcosim::master
