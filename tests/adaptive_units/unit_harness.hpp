// Loading the adaptive units' packed FMUs in tests, setting and reading variables by name, and
// the small FIR loop the controllers are run in.
#pragma once

#include "master/importer/fmu.hpp"
#include "master/importer/instance.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace avcosim::adaptive_units_test {

inline constexpr double kPeriod = 1.0 / 1600.0;

const std::shared_ptr<importer::Fmu>& packedUnit(const std::string& modelIdentifier);

// An FIR file in the test's temporary folder.
std::filesystem::path writeFir(const std::string& name, const std::vector<double>& taps);

// Instance of the unit with the given start values (name, text), set up at t = 0 and left in
// initialization mode (exitInitializationMode is the caller's: it is where parameters are checked).
importer::Instance instantiate(const std::string& modelIdentifier,
                               const std::vector<std::pair<std::string, std::string>>& startValues);

double getReal(importer::Instance& instance, const std::string& name);
void setReal(importer::Instance& instance, const std::string& name, double value);

// A secondary path with a delay and a lightly damped ring, h[0] = 0 as a sampled plant has.
std::vector<double> ringingPath();

// Disturbance of the tests: two sines, 40 and 110 Hz.
double twoSines(double t);

}  // namespace avcosim::adaptive_units_test
