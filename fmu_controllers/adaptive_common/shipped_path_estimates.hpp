// The path estimates the adaptive controller units ship in resources/, the defaults of their
// FIR-file parameters: paths of the adaptive-study plant (fmu_plant/resources/adaptive_study.urdf)
// identified by NLMS at build time (avcosim-path-estimates), at the lengths and with the settings
// of the adaptive study: 800 taps of u -> am2 for the plain feedforward filters, 1600 taps of
// u -> am2 for the feedback and transform-domain forms and of the coupling u -> am1.
#pragma once

#include <cstddef>
#include <string>

namespace avcosim::controllers {

struct ShippedPathEstimate {
    const char* file;          // name in resources/
    const char* path;          // "secondary" (u -> am2) or "coupling" (u -> am1)
    const char* input;         // plant input driven (plantModel name)
    const char* acceleration;  // acceleration measured (plantModel name; the unit's am adds noise)
    std::size_t length;        // taps
    std::size_t samples;       // identification run
    double stepSize;           // NLMS mu
};

inline constexpr ShippedPathEstimate kSecondaryPath800{"secondary_path_800.json", "secondary", "u", "a2", 800, 30000, 0.3};
inline constexpr ShippedPathEstimate kSecondaryPath1600{"secondary_path_1600.json", "secondary", "u", "a2", 1600, 60000,
                                                        0.3};
inline constexpr ShippedPathEstimate kCouplingPath1600{"coupling_path_1600.json", "coupling", "u", "a1", 1600, 60000, 0.6};
inline constexpr ShippedPathEstimate kShippedPathEstimates[] = {kSecondaryPath800, kSecondaryPath1600,
                                                                kCouplingPath1600};

// The description of a FIR-file parameter estimating `what`: relative to resources/ or absolute,
// its default, what an empty name means (emptyMeaning; "" when the parameter needs a file), and
// the shipped estimates of `path`.
std::string pathFileDescription(const std::string& what, const std::string& defaultFile, const char* path,
                                const std::string& emptyMeaning = "");

}  // namespace avcosim::controllers
