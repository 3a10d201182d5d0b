// Uncertain systems as linear fractional transformations: a generalized system M(s) whose first
// inputs and outputs are the channels of a block-diagonal uncertainty Delta, normalised so that
// the admissible set is every structured Delta of size <= 1; a plant of the set is the upper LFT
// Fu(M, Delta) = M22 + M21 Delta (I - M11 Delta)^-1 M12.
#pragma once

#include "core/robust/block_structure.hpp"
#include "core/lti/state_space.hpp"

#include <functional>
#include <map>
#include <string>
#include <variant>
#include <vector>

namespace avcosim::robust {

enum class UncertaintyKind { RealParameter, ComplexDynamic };

struct UncertainElement {
    std::string name;
    UncertaintyKind kind = UncertaintyKind::RealParameter;
    // RealParameter: multiplicity of the repeated scalar; ComplexDynamic: the block is size x size.
    int size = 1;
    // RealParameter: value = centre() + halfWidth() * delta with delta in [-1, 1].
    double nominal = 0.0, low = 0.0, high = 0.0;
    // ComplexDynamic: every stable Delta(s) with ||Delta||_inf <= bound.
    double bound = 1.0;

    double centre() const { return 0.5 * (low + high); }
    double halfWidth() const { return 0.5 * (high - low); }
    // Normalised delta of a parameter value, and back.
    double normalized(double value) const { return (value - centre()) / halfWidth(); }
    double valueAt(double delta) const { return centre() + halfWidth() * delta; }
};

// A weighted complex dynamic block; the weighting belongs to M.
UncertainElement complexBlock(std::string name, int size, double bound);

// Names of the Delta channels of element `name`, index from 1: M's input driven by Delta's
// output ("k_in1") and M's output feeding Delta's input ("k_out1").
std::string deltaInputName(const std::string& element, int index);
std::string deltaOutputName(const std::string& element, int index);

struct ParameterRange {
    std::string name;
    double nominal = 0.0, low = 0.0, high = 0.0;  // low <= nominal <= high, low < high
};

// A model whose matrices [A B; C D] depend affinely on real parameters (values in the order of
// the ranges), e.g. the carts as a function of (k, b).
using ParametricModel = std::function<lti::StateSpace(const std::vector<double>& values)>;

struct PulledOutParameters {
    // M: inputs [p1_in1..p1_inR1, p2_in1.., the model's inputs], outputs [p1_out1.., the model's
    // outputs], at the centre of every range; channel signals in physical units:
    // w = (p - centre) z, so that [A B; C D](p) = S(centre) + sum_i (p_i - c_i) L_i R_i.
    lti::StateSpace system;
    std::vector<UncertainElement> parameters;  // size = rank of each coefficient matrix
};

// Pulls every parameter out of the model: its coefficient matrix S_i = d[A B; C D]/dp_i is
// factored by an SVD, S_i = L_i R_i with rank r_i = the number of singular values above
// rankTolerance * sigma_1, which is the multiplicity of the repeated scalar. Throws
// std::invalid_argument when the model is not affine in the parameters within affineTolerance
// (relative to the size of the matrices), when its dimensions or names change with the values, or
// when a range is invalid; a parameter that the model does not depend on is an error too.
PulledOutParameters pullOutParameters(const ParametricModel& model, const std::vector<ParameterRange>& ranges,
                                      double rankTolerance = 1e-10, double affineTolerance = 1e-9);

// The value of one element in a substitution: a real parameter's value (physical units), or a
// dynamic block's stable system (size x size, physical units: its norm should be <= bound; a
// static gain is a system without states).
using ElementValue = std::variant<double, lti::StateSpace>;
using UncertainValues = std::map<std::string, ElementValue>;

class UncertainSystem {
public:
    // M must name every input and output. For each element it must have the inputs
    // deltaInputName(name, 1..size) and outputs deltaOutputName(name, 1..size), in physical units
    // (w = (p - centre) z for a real parameter, w = Delta z for a dynamic block). They are moved in
    // front in the order of the elements and normalised by halfWidth() or bound. Throws
    // std::invalid_argument naming a missing channel, a duplicate element or an invalid range.
    UncertainSystem(const lti::StateSpace& M, std::vector<UncertainElement> elements);

    // Normalised M: inputs [Delta channels; the others], outputs [Delta channels; the others].
    const lti::StateSpace& lft() const { return M_; }
    const std::vector<UncertainElement>& elements() const { return elements_; }
    Eigen::Index deltaChannels() const { return deltaChannels_; }
    // M11: what the uncertainty sees (Delta channels only).
    lti::StateSpace seenByUncertainty() const;

    // Every real parameter at its nominal value and every dynamic block zero (Delta = 0 when
    // the nominals are the centres of their ranges, as in the study).
    lti::StateSpace nominal() const;
    // Fu(M, Delta) for a value of every element (none missing, none unknown). Throws
    // std::invalid_argument for a wrong kind of value, a dynamic block of the wrong size, an
    // unstable or discrete one, or an ill-posed loop.
    lti::StateSpace substitute(const UncertainValues& values) const;

    // Random members of the set: real parameters uniform over their ranges; dynamic blocks
    // r * bound * Q * (a - s)/(a + s) with r uniform in [0, 1], Q a random orthogonal matrix and
    // the all-pass corner a log-uniform over [minCorner, maxCorner] rad/s.
    struct SamplingOptions {
        double minCorner = 0.1;
        double maxCorner = 1000.0;
    };
    std::vector<UncertainValues> sampleValues(unsigned seed, int count, const SamplingOptions& options) const;
    std::vector<UncertainValues> sampleValues(unsigned seed, int count) const { return sampleValues(seed, count, {}); }
    std::vector<lti::StateSpace> sample(unsigned seed, int count) const;

    // RepeatedReal{multiplicity} or ComplexFull{size} per element, in channel order; with the
    // performance block, a ComplexFull block of size max(inputs, outputs) of the other signals is
    // appended (see robust_performance.hpp for the matching zero padding).
    BlockStructure blockStructure(bool withPerformanceBlock = false) const;

    // The lower LFT with a controller on the last nMeasurements outputs and nControls inputs; the
    // Delta channels and the elements stay. Names the closed loop's other signals after M's.
    UncertainSystem closeLoop(const lti::StateSpace& controller, int nMeasurements, int nControls) const;

    // Signal counts outside the Delta channels.
    Eigen::Index otherInputs() const { return M_.inputCount() - deltaChannels_; }
    Eigen::Index otherOutputs() const { return M_.outputCount() - deltaChannels_; }

private:
    UncertainSystem() = default;
    lti::StateSpace M_;
    std::vector<UncertainElement> elements_;
    Eigen::Index deltaChannels_ = 0;
};

}  // namespace avcosim::robust
