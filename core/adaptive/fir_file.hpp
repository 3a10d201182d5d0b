// FIR coefficient files, in one of two formats chosen by the file name:
//
// *.json   {"taps": [h0, h1, ...], "sample_rate": 1600}
//          "sample_rate" (Hz) may be left out when unknown.
// other    plain text, one coefficient per line, h0 first. Blank lines are skipped and '#'
//          starts a comment; a comment line "# sample_rate: 1600" states the sample rate.
//
// Every malformed file is refused with a FirFileError naming the file and, for text, the line.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <vector>

namespace avcosim::adaptive {

struct FirModel {
    std::vector<double> taps;
    double sampleRate = 0.0;  // Hz; 0: not stated
};

struct FirFileError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

FirModel readFirFile(const std::filesystem::path& path);
// Writes with full double precision, so that reading back gives the same taps bit for bit.
void writeFirFile(const std::filesystem::path& path, const FirModel& model);

// Throws FirFileError if the model states a sample rate other than expectedHz.
void requireSampleRate(const FirModel& model, double expectedHz, const std::filesystem::path& source);

}  // namespace avcosim::adaptive
