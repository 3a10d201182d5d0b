// One path of the plant identified by co-simulation: ThreeCartPlant.fmu (adaptive_study) and
// NlmsIdentifier.fmu stepped together by the master (Jacobi) at 1600 Hz, the identifier's
// white-noise excitation driving the path's input and the path's output fed back to it.
//
// Timing (Jacobi): the response read at sample n was produced with the excitation held up to
// sample n-1, so estimate[k] is the response k samples after the input, as trueImpulseResponse.
#pragma once

#include "master/studies/common/plant_paths.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace avcosim::master {

struct IdentificationSettings {
    std::size_t length = 800;
    std::size_t samples = 30000;   // Annex B
    double stepSize = 0.6;         // Annex B2, B3 (B1: 0.3)
    double excitationStd = 1.0;    // N (d) or command units (u)
    int seed = 1;                  // excitation; the sensor noise takes seed + 1000
};

struct IdentifiedPath {
    std::vector<double> estimate;
    std::vector<double> error, response;  // the identifier's a priori error and the path's output, per sample
    std::string csv;           // co-simulation record, relative to the folder
    std::string estimateFile;  // the identifier's FIR output, relative to the folder
    std::string tag;           // "<path>_L<length>"
};

// Writes into folder: <tag>.ssd, <tag>.csv (time, excitation, error, misalignment, response),
// <tag>_estimate.json and, as the identifier's misalignment reference, trueFile (a FIR file of
// the true response; may be empty for none). Throws when the run fails.
IdentifiedPath identifyPath(const std::filesystem::path& folder, const PlantPath& path,
                            const IdentificationSettings& settings, const std::string& trueFile);

// Column names in the record.
inline constexpr const char* kErrorColumn = "identifier.error";
inline constexpr const char* kMisalignmentColumn = "identifier.misalignment";

}  // namespace avcosim::master
