// Interconnection of systems, by signal name (connect) and by position (series, parallel,
// feedback, lower LFT), so that a generalized plant reads as named blocks joined by signals.
#pragma once

#include "core/lti/state_space.hpp"

#include <string>
#include <vector>

namespace avcosim::lti {

// Joins blocks by signal name, as MATLAB's connect: every block output is a signal (names must
// be unique across blocks); every block input is driven by the signal of the same name, which is
// a block output or one of externalInputs (an external input may drive several block inputs, and
// must not also be a block output). The result maps externalInputs to externalOutputs, each of
// which is any signal. Sums are blocks too: see sumblk(). Algebraic loops are solved when
// well-posed. Throws std::invalid_argument naming the unknown, undriven or duplicate signal,
// or the signals of an ill-posed loop.
StateSpace connect(const std::vector<StateSpace>& blocks, const std::vector<std::string>& externalInputs,
                   const std::vector<std::string>& externalOutputs);

// second(first(u)): first's outputs feed second's inputs in order. Inputs named as first's,
// outputs as second's.
StateSpace series(const StateSpace& first, const StateSpace& second);
// a(u) + b(u), names of a.
StateSpace parallel(const StateSpace& a, const StateSpace& b);
// Closes u = r + sign * K(y) around the plant G: r -> y, names of G (sign -1: negative feedback).
StateSpace feedback(const StateSpace& G, const StateSpace& K, double sign = -1.0);
// Lower LFT: P's last nControls inputs are driven by K, whose inputs are P's last nMeasurements
// outputs. The result maps P's other inputs to P's other outputs, with their names.
StateSpace lowerLft(const StateSpace& P, const StateSpace& K, int nMeasurements, int nControls);

// The subsystem from the named inputs to the named outputs, in the order given (sys(out, in)).
StateSpace selectSignals(const StateSpace& sys, const std::vector<std::string>& outputs,
                         const std::vector<std::string>& inputs);

}  // namespace avcosim::lti
