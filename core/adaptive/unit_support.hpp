// Helpers the adaptive co-simulation units share, kept free of FMI: the sample period check and
// the loading of path estimates named by file parameters.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace avcosim::adaptive {

// The rate every adaptive filter of the study runs at (Hz).
inline constexpr double studySampleRate = 1600.0;

// Empty if h is one sample period at sampleRate (to rounding); otherwise why not.
std::optional<std::string> samplePeriodMismatch(double h, double sampleRate, const std::string& unitName);

// Reads the FIR file named by a parameter: a relative name is looked up in resourceDirectory.
// Throws FirFileError (or std::invalid_argument for an empty name) naming the parameter.
std::vector<double> loadPathEstimate(const std::string& fileName, const std::string& resourceDirectory,
                                     const std::string& parameterName, double sampleRate);

// Where a file parameter points to: absolute names as given, relative ones in resourceDirectory.
std::string resolveFileParameter(const std::string& fileName, const std::string& resourceDirectory);

}  // namespace avcosim::adaptive
