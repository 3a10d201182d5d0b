// The FIR-file parameters of the adaptive units (secondaryPathFile, couplingPathFile,
// trueResponseFile): where a name points to, and the path estimate it names.
#pragma once

#include "fmi/unit.hpp"

#include <string>
#include <vector>

namespace avcosim::controllers {

// Reads the FIR file named by a file parameter (resolved by Context::resourceFile), which must be
// sampled at the study's rate when it says its rate. Throws fmi::UnitError naming the unit and the
// parameter when the name is empty or the file is missing or malformed.
std::vector<double> loadPathParameter(const fmi::Context& context, const std::string& fileName,
                                      const std::string& parameterName, const std::string& unitName);

}  // namespace avcosim::controllers
