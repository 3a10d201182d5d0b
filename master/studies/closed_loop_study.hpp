// Study "closed_loop" (issue 2, item 6): x2 of the robust-study plant under coloured noise,
// open loop vs LQG closed loop, run by Jacobi and Gauss-Seidel, each compared with the
// monolithic solution of the same loop; plus how that gap shrinks with the step.
#pragma once

#include <filesystem>

namespace avcosim::master {

void runClosedLoopStudy(const std::filesystem::path& folder);

}  // namespace avcosim::master
