// Magnitudes from the disturbance dist to xm2, am2, am3 and fs, open loop and closed by each
// controller (the study's design model), as one CSV in dB and one plot per output.
#pragma once

#include "core/plant/structure.hpp"
#include "core/robust_problem/robust_designs.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace avcosim::master {

// Writes folder/bode.csv and folder/bode_<output>.png (+ .gp); returns the plots' file names,
// or "<name>: not drawn: reason" entries for the ones gnuplot could not draw.
std::vector<std::string> writeBodeComparison(const plant::Structure& structure,
                                             const std::vector<robust_problem::StudyController>& controllers,
                                             const std::filesystem::path& folder);

}  // namespace avcosim::master
