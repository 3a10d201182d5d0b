// The two orderings of a fixed-step co-simulation.
//
// Jacobi: at each communication point every unit's inputs are set from the outputs all units
// had at that point, then every unit steps. An output at point n therefore reflects the inputs
// the unit received at point n-1 (one step of coupling delay on every connection).
//
// Gauss-Seidel: units step one after another in the order of the connection graph; a unit's
// inputs come from outputs already advanced to the next point when their source stepped
// earlier in the same round. Where the graph has a cycle, the cycle is broken at a documented
// place (see StepOrder) and only the connections into that unit keep the one-step delay.
//
// Neither iterates within a communication point. A cycle closed through direct feedthrough (an
// algebraic loop, see algebraic_loops.hpp) is therefore never solved: Gauss-Seidel delays it by
// one step at the broken connection, Jacobi at every connection. The run's notes say which.
#pragma once

#include <string>
#include <string_view>

namespace avcosim::master {

enum class Algorithm { Jacobi, GaussSeidel };

// Accepts "jacobi" and "gauss-seidel"; throws std::invalid_argument naming both otherwise.
Algorithm parseAlgorithm(std::string_view text);
std::string algorithmName(Algorithm algorithm);

}  // namespace avcosim::master
