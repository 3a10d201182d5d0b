// Study "closed_loop" (issue 2, item 6): x2 of the robust-study plant under coloured noise,
// open loop vs LQG closed loop, run by Jacobi and Gauss-Seidel, each compared with the
// monolithic solution of the same loop; plus how that gap shrinks with the step.
#pragma once

#include "master/studies/closed_loop/closed_loop_setup.hpp"

#include <filesystem>

namespace avcosim::master {

// designClosedLoop on robust_study.urdf as the packed ThreeCartPlant ships it in its resources,
// so that the design and the co-simulated plant are the same structure, with or without sources.
ClosedLoopDesign designClosedLoopOnPackedPlant(const std::filesystem::path& folder);

void runClosedLoopStudy(const std::filesystem::path& folder);

}  // namespace avcosim::master
