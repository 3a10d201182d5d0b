// Summing junctions written as equations of signal names, like MATLAB's sumblk.
#pragma once

#include "core/lti/state_space.hpp"

#include <string>
#include <vector>

namespace avcosim::lti {

struct SumBlock {
    struct Term {
        double sign;  // +1 or -1
        std::string signal;
    };
    std::string output;
    std::vector<Term> terms;
};

// Parses "m1 = am2 + nu1", "e = -y + r", "a=b": one output name, '=', then signed names.
// Names are letters, digits, '_' and '.'; an input may appear only once. Throws
// std::invalid_argument quoting the expression and what is wrong.
SumBlock parseSumBlock(const std::string& expression);

// The static block of a sum: inputs are the terms' signals, the output its left-hand side.
StateSpace sumBlock(const SumBlock& sum);
StateSpace sumblk(const std::string& expression);

}  // namespace avcosim::lti
