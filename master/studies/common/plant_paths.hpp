// The four signal paths of the adaptive-study plant (section 5.2 of the study) and their true
// sampled impulse responses, from the plant model discretised exactly (zero-order hold) at the
// study's 1600 Hz.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace avcosim::master {

struct PlantPath {
    std::string key;          // file and metric prefix, e.g. "secondary"
    std::string title;        // e.g. "secondary path u -> am2"
    std::string input;        // plant input driven: "u" (actuator command) or "d" (disturbance force)
    std::string output;       // plant output measured: "am1" or "am2"
};

// primary (d -> am2), secondary (u -> am2), coupling (u -> am1), image (d -> am1).
const std::array<PlantPath, 4>& plantPaths();
const PlantPath& plantPath(const std::string& key);

// The response at sample k to a unit input held over the first sample, as the plant unit reports
// it: its outputs at t_n are those at the end of the step [t_(n-1), t_n], so the direct term D
// (a force on the measured cart) shows at the end of the sample it is held over:
// h[0] = 0, h[1] = C Bd + D, h[k] = C Ad^(k-1) Bd, Ad, Bd the exact ZOH map over 1/1600 s.
std::vector<double> trueImpulseResponse(const PlantPath& path, std::size_t taps);

// Share of the response's energy in its first `taps` samples (of a long response).
double energyShare(const std::vector<double>& response, std::size_t taps);

}  // namespace avcosim::master
