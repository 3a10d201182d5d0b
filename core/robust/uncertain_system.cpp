#include "core/robust/uncertain_system.hpp"

#include "core/lti/interconnect.hpp"
#include "core/lti/loop_closure.hpp"
#include "core/robust/stability.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <stdexcept>

namespace avcosim::robust {

namespace {

using Eigen::Index;
using Eigen::MatrixXd;

[[noreturn]] void fail(const std::string& message) { throw std::invalid_argument(message); }

// [A B; C D] as one matrix.
MatrixXd stacked(const lti::StateSpace& s) {
    MatrixXd S(s.states() + s.outputCount(), s.states() + s.inputCount());
    S << s.A, s.B, s.C, s.D;
    return S;
}

void checkRange(const std::string& name, double nominal, double low, double high) {
    if (!(low < high) || !(low <= nominal && nominal <= high) || !std::isfinite(low) || !std::isfinite(high))
        fail("uncertain parameter '" + name + "': needs low < high and nominal within [low, high] (got nominal " +
             std::to_string(nominal) + ", range [" + std::to_string(low) + ", " + std::to_string(high) + "])");
}

void checkElement(const UncertainElement& e) {
    if (e.name.empty()) fail("uncertain element without a name");
    if (e.size < 1) fail("uncertain element '" + e.name + "': size must be >= 1");
    if (e.kind == UncertaintyKind::RealParameter) checkRange(e.name, e.nominal, e.low, e.high);
    else if (!(e.bound > 0.0) || !std::isfinite(e.bound))
        fail("uncertain element '" + e.name + "': the bound must be positive and finite");
}

std::vector<std::string> channelNames(const UncertainElement& e, bool inputs) {
    std::vector<std::string> names;
    for (int i = 1; i <= e.size; ++i) names.push_back(inputs ? deltaInputName(e.name, i) : deltaOutputName(e.name, i));
    return names;
}

// The names not in `taken`, in their order.
std::vector<std::string> remaining(const std::vector<std::string>& all, const std::set<std::string>& taken) {
    std::vector<std::string> rest;
    for (const auto& name : all)
        if (!taken.count(name)) rest.push_back(name);
    return rest;
}

// The normalised block of one element as a system (size x size).
lti::StateSpace normalizedBlock(const UncertainElement& e, const ElementValue& value) {
    if (e.kind == UncertaintyKind::RealParameter) {
        const double* p = std::get_if<double>(&value);
        if (!p) fail("substitute: real parameter '" + e.name + "' needs a number");
        if (!std::isfinite(*p)) fail("substitute: real parameter '" + e.name + "' is not finite");
        return lti::staticGain(e.normalized(*p) * MatrixXd::Identity(e.size, e.size));
    }
    const lti::StateSpace* s = std::get_if<lti::StateSpace>(&value);
    if (!s) fail("substitute: dynamic block '" + e.name + "' needs a system");
    s->validate();
    if (s->inputCount() != e.size || s->outputCount() != e.size)
        fail("substitute: dynamic block '" + e.name + "' must be " + std::to_string(e.size) + "x" +
             std::to_string(e.size) + ", got " + std::to_string(s->outputCount()) + "x" +
             std::to_string(s->inputCount()));
    if (s->isDiscrete()) fail("substitute: dynamic block '" + e.name + "' is discrete-time");
    if (!s->isStatic() && spectralAbscissa(s->A) >= 0.0) fail("substitute: dynamic block '" + e.name + "' is unstable");
    if (!s->A.allFinite() || !s->B.allFinite() || !s->C.allFinite() || !s->D.allFinite())
        fail("substitute: dynamic block '" + e.name + "' has non-finite entries");
    lti::StateSpace n = *s;
    n.C /= e.bound;
    n.D /= e.bound;
    n.inputs.clear();
    n.outputs.clear();
    return n;
}

Eigen::MatrixXd randomOrthogonal(int size, std::mt19937& rng) {
    std::normal_distribution<double> normal;
    MatrixXd g(size, size);
    for (Index i = 0; i < g.size(); ++i) g.data()[i] = normal(rng);
    return Eigen::HouseholderQR<MatrixXd>(g).householderQ();
}

}  // namespace

UncertainElement complexBlock(std::string name, int size, double bound) {
    UncertainElement e;
    e.name = std::move(name);
    e.kind = UncertaintyKind::ComplexDynamic;
    e.size = size;
    e.bound = bound;
    checkElement(e);
    return e;
}

std::string deltaInputName(const std::string& element, int index) { return element + "_in" + std::to_string(index); }
std::string deltaOutputName(const std::string& element, int index) { return element + "_out" + std::to_string(index); }

PulledOutParameters pullOutParameters(const ParametricModel& model, const std::vector<ParameterRange>& ranges,
                                      double rankTolerance, double affineTolerance) {
    if (ranges.empty()) fail("pullOutParameters: no parameters");
    std::vector<double> centre;
    for (const auto& r : ranges) {
        checkRange(r.name, r.nominal, r.low, r.high);
        centre.push_back(0.5 * (r.low + r.high));
    }
    const lti::StateSpace base = model(centre);
    base.validate();
    if (base.isDiscrete()) fail("pullOutParameters: the model is discrete-time");
    auto evaluate = [&](const std::vector<double>& values) {
        const lti::StateSpace s = model(values);
        s.validate();
        if (s.states() != base.states() || s.inputCount() != base.inputCount() || s.outputCount() != base.outputCount() ||
            s.inputs != base.inputs || s.outputs != base.outputs)
            fail("pullOutParameters: the model's dimensions or signal names change with the parameter values");
        return stacked(s);
    };
    const MatrixXd S0 = stacked(base);
    const Index n = base.states();
    std::vector<MatrixXd> coefficients;
    double scale = S0.norm();
    for (std::size_t i = 0; i < ranges.size(); ++i) {
        std::vector<double> plus = centre, minus = centre;
        const double h = 0.5 * (ranges[i].high - ranges[i].low);
        plus[i] += h;
        minus[i] -= h;
        const MatrixXd Sp = evaluate(plus), Sm = evaluate(minus);
        coefficients.push_back((Sp - Sm) / (2.0 * h));
        scale += h * coefficients.back().norm();
        // An affine model has S(c + h e_i) + S(c - h e_i) = 2 S(c).
        if ((Sp + Sm - 2.0 * S0).norm() > affineTolerance * std::max(1.0, scale))
            fail("pullOutParameters: the model is not affine in '" + ranges[i].name + "'");
    }
    // Joint check at the lower corner: the effects of the parameters must add.
    std::vector<double> corner;
    MatrixXd predicted = S0;
    for (std::size_t i = 0; i < ranges.size(); ++i) {
        corner.push_back(ranges[i].low);
        predicted -= 0.5 * (ranges[i].high - ranges[i].low) * coefficients[i];
    }
    if ((evaluate(corner) - predicted).norm() > affineTolerance * std::max(1.0, scale))
        fail("pullOutParameters: the parameters do not enter additively (products of parameters are not affine)");

    // Factor each coefficient matrix as L R with the rank as inner dimension.
    std::vector<MatrixXd> lefts, rights;
    PulledOutParameters result;
    Index channels = 0;
    for (std::size_t i = 0; i < ranges.size(); ++i) {
        const Eigen::JacobiSVD<MatrixXd> svd(coefficients[i], Eigen::ComputeThinU | Eigen::ComputeThinV);
        const Eigen::VectorXd& s = svd.singularValues();
        const Index rank = s.size() > 0 && s(0) > 0.0 ? (s.array() > rankTolerance * s(0)).count() : 0;
        if (rank == 0) fail("pullOutParameters: the model does not depend on '" + ranges[i].name + "'");
        const Eigen::VectorXd root = s.head(rank).cwiseSqrt();
        lefts.push_back(svd.matrixU().leftCols(rank) * root.asDiagonal());
        rights.push_back(root.asDiagonal() * svd.matrixV().leftCols(rank).transpose());
        UncertainElement e;
        e.name = ranges[i].name;
        e.kind = UncertaintyKind::RealParameter;
        e.size = static_cast<int>(rank);
        e.nominal = ranges[i].nominal;
        e.low = ranges[i].low;
        e.high = ranges[i].high;
        result.parameters.push_back(e);
        channels += rank;
    }
    MatrixXd L(S0.rows(), channels), R(channels, S0.cols());
    for (std::size_t i = 0, at = 0; i < lefts.size(); at += lefts[i].cols(), ++i) {
        L.middleCols(at, lefts[i].cols()) = lefts[i];
        R.middleRows(at, rights[i].rows()) = rights[i];
    }
    lti::StateSpace& M = result.system;
    const Index m = base.inputCount(), p = base.outputCount();
    M.A = base.A;
    M.B.resize(n, channels + m);
    M.B << L.topRows(n), base.B;
    M.C.resize(channels + p, n);
    M.C << R.leftCols(n), base.C;
    M.D.setZero(channels + p, channels + m);
    M.D.topRightCorner(channels, m) = R.rightCols(m);
    M.D.bottomLeftCorner(p, channels) = L.bottomRows(p);
    M.D.bottomRightCorner(p, m) = base.D;
    for (const auto& e : result.parameters) {
        for (auto& name : channelNames(e, true)) M.inputs.push_back(name);
        for (auto& name : channelNames(e, false)) M.outputs.push_back(name);
    }
    auto named = [](const std::vector<std::string>& names, Index count, const std::string& stem) {
        if (!names.empty()) return names;
        std::vector<std::string> generated;
        for (Index i = 0; i < count; ++i) generated.push_back(stem + std::to_string(i + 1));
        return generated;
    };
    for (auto& name : named(base.inputs, m, "u")) M.inputs.push_back(name);
    for (auto& name : named(base.outputs, p, "y")) M.outputs.push_back(name);
    return result;
}

UncertainSystem::UncertainSystem(const lti::StateSpace& M, std::vector<UncertainElement> elements)
    : elements_(std::move(elements)) {
    M.validate();
    if (M.isDiscrete()) fail("UncertainSystem: M is discrete-time");
    if (M.inputs.size() != static_cast<std::size_t>(M.inputCount()) ||
        M.outputs.size() != static_cast<std::size_t>(M.outputCount()))
        fail("UncertainSystem: M must name every input and output");
    if (elements_.empty()) fail("UncertainSystem: no uncertain elements");
    std::set<std::string> names, takenInputs, takenOutputs;
    std::vector<std::string> inputs, outputs;
    for (const auto& e : elements_) {
        checkElement(e);
        if (!names.insert(e.name).second) fail("UncertainSystem: element '" + e.name + "' appears twice");
        for (auto& name : channelNames(e, true)) {
            takenInputs.insert(name);
            inputs.push_back(name);
        }
        for (auto& name : channelNames(e, false)) {
            takenOutputs.insert(name);
            outputs.push_back(name);
        }
        deltaChannels_ += e.size;
    }
    for (auto& name : remaining(M.inputs, takenInputs)) inputs.push_back(name);
    for (auto& name : remaining(M.outputs, takenOutputs)) outputs.push_back(name);
    if (inputs.size() != M.inputs.size() || outputs.size() != M.outputs.size())
        fail("UncertainSystem: M lacks Delta channels (expected '<element>_in<i>' inputs and '<element>_out<i>' "
             "outputs for i = 1..size of every element)");
    try {
        M_ = lti::selectSignals(M, outputs, inputs);
    } catch (const std::invalid_argument& e) {
        fail(std::string("UncertainSystem: ") + e.what());
    }
    for (std::size_t i = 0, at = 0; i < elements_.size(); at += elements_[i].size, ++i) {
        const auto& e = elements_[i];
        const double scale = e.kind == UncertaintyKind::RealParameter ? e.halfWidth() : e.bound;
        M_.B.middleCols(at, e.size) *= scale;
        M_.D.middleCols(at, e.size) *= scale;
    }
}

lti::StateSpace UncertainSystem::seenByUncertainty() const {
    const Index d = deltaChannels_;
    lti::StateSpace m11;
    m11.A = M_.A;
    m11.B = M_.B.leftCols(d);
    m11.C = M_.C.topRows(d);
    m11.D = M_.D.topLeftCorner(d, d);
    m11.inputs.assign(M_.inputs.begin(), M_.inputs.begin() + d);
    m11.outputs.assign(M_.outputs.begin(), M_.outputs.begin() + d);
    return m11;
}

lti::StateSpace UncertainSystem::nominal() const {
    UncertainValues values;
    for (const auto& e : elements_) {
        if (e.kind == UncertaintyKind::RealParameter) values[e.name] = e.nominal;
        else values[e.name] = lti::staticGain(MatrixXd::Zero(e.size, e.size));
    }
    return substitute(values);
}

lti::StateSpace UncertainSystem::substitute(const UncertainValues& values) const {
    for (const auto& [name, value] : values)
        if (std::none_of(elements_.begin(), elements_.end(), [&](const UncertainElement& e) { return e.name == name; }))
            fail("substitute: no uncertain element '" + name + "'");
    std::vector<lti::StateSpace> blocks;
    for (const auto& e : elements_) {
        const auto it = values.find(e.name);
        if (it == values.end()) fail("substitute: no value for uncertain element '" + e.name + "'");
        blocks.push_back(normalizedBlock(e, it->second));
    }
    const lti::StateSpace delta = lti::append(blocks);
    // Fu(M, Delta) is the lower LFT of M with the Delta channels moved last.
    std::vector<std::string> inputs(M_.inputs.begin() + deltaChannels_, M_.inputs.end());
    std::vector<std::string> outputs(M_.outputs.begin() + deltaChannels_, M_.outputs.end());
    inputs.insert(inputs.end(), M_.inputs.begin(), M_.inputs.begin() + deltaChannels_);
    outputs.insert(outputs.end(), M_.outputs.begin(), M_.outputs.begin() + deltaChannels_);
    const int d = static_cast<int>(deltaChannels_);
    try {
        return lti::lowerLft(lti::selectSignals(M_, outputs, inputs), delta, d, d);
    } catch (const std::invalid_argument& e) {
        fail(std::string("substitute: ") + e.what());
    }
}

std::vector<UncertainValues> UncertainSystem::sampleValues(unsigned seed, int count, const SamplingOptions& options) const {
    if (count < 0) fail("sampleValues: negative count");
    if (!(options.minCorner > 0.0) || !(options.maxCorner >= options.minCorner))
        fail("sampleValues: all-pass corners need 0 < minCorner <= maxCorner");
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<UncertainValues> samples;
    for (int k = 0; k < count; ++k) {
        UncertainValues values;
        for (const auto& e : elements_) {
            if (e.kind == UncertaintyKind::RealParameter) {
                values[e.name] = e.low + (e.high - e.low) * unit(rng);
                continue;
            }
            const double a = options.minCorner * std::pow(options.maxCorner / options.minCorner, unit(rng));
            const MatrixXd gain = unit(rng) * e.bound * randomOrthogonal(e.size, rng);
            // gain * (a - s)/(a + s) = gain * (-1 + 2a/(s + a))
            lti::StateSpace block;
            block.A = -a * MatrixXd::Identity(e.size, e.size);
            block.B = 2.0 * a * MatrixXd::Identity(e.size, e.size);
            block.C = gain;
            block.D = -gain;
            values[e.name] = block;
        }
        samples.push_back(std::move(values));
    }
    return samples;
}

std::vector<lti::StateSpace> UncertainSystem::sample(unsigned seed, int count) const {
    std::vector<lti::StateSpace> plants;
    for (const auto& values : sampleValues(seed, count)) plants.push_back(substitute(values));
    return plants;
}

BlockStructure UncertainSystem::blockStructure(bool withPerformanceBlock) const {
    BlockStructure blocks;
    for (const auto& e : elements_)
        blocks.push_back({e.kind == UncertaintyKind::RealParameter ? BlockKind::RepeatedReal : BlockKind::ComplexFull, e.size});
    if (withPerformanceBlock) {
        const Index size = std::max(otherInputs(), otherOutputs());
        if (size == 0) fail("blockStructure: no performance signals besides the Delta channels");
        blocks.push_back({BlockKind::ComplexFull, static_cast<int>(size)});
    }
    return blocks;
}

UncertainSystem UncertainSystem::closeLoop(const lti::StateSpace& controller, int nMeasurements, int nControls) const {
    if (nMeasurements > otherOutputs() || nControls > otherInputs())
        fail("closeLoop: the controller's signals overlap the Delta channels");
    UncertainSystem closed;
    closed.M_ = lti::lowerLft(M_, controller, nMeasurements, nControls);
    closed.elements_ = elements_;
    closed.deltaChannels_ = deltaChannels_;
    return closed;
}

}  // namespace avcosim::robust
