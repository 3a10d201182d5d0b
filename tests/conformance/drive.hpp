// Driving an instance the same way in every check and in both FMI versions: start values from the
// command line, initialization, deterministic inputs, the outputs after each step. Every call is
// checked: a status worse than fmi2Warning / fmi3Warning throws std::runtime_error naming the
// call and the FMU's last messages.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "tests/conformance/tested_fmu.hpp"

namespace avcosim::conformance {

using Starts = std::vector<std::pair<std::string, std::string>>;  // NAME=VALUE

// Values of every non-String output after each step, in description order.
using Trajectory = std::vector<double>;

void require(Status status, const std::string& call, const TestedInstance& instance);

// Sets a variable from text, parsed by its type ("true"/"false"/"1"/"0" for Boolean).
void setStart(TestedInstance& instance, const TestedDescription& md, const std::string& name, const std::string& value);

// Enters initialization mode at the description's start time with `starts` applied before, and
// leaves it.
void initialize(TestedInstance& instance, const TestedDescription& md, const Starts& starts);

// Sets every Float64 input to a deterministic signal of k scaled by `amplitude` (0: their start).
void setInputs(TestedInstance& instance, const TestedDescription& md, int k, double amplitude);

Trajectory outputs(TestedInstance& instance, const TestedDescription& md);

// Steps k = first .. first+count-1 from t0 + k*h (h the default step), setting the inputs before
// each step, recording the outputs after it.
Trajectory run(TestedInstance& instance, const TestedDescription& md, int first, int count, double amplitude = 1.0);

// Bit-for-bit equality (NaN == NaN with the same payload, 0.0 != -0.0); names the first difference.
std::string firstDifference(const Trajectory& a, const Trajectory& b);

}  // namespace avcosim::conformance
