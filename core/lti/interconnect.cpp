#include "core/lti/interconnect.hpp"

#include "core/lti/loop_closure.hpp"

#include <map>
#include <stdexcept>

namespace avcosim::lti {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument(what); }

std::map<std::string, Index> indexNames(const std::vector<std::string>& names, const std::string& what) {
    std::map<std::string, Index> index;
    for (std::size_t i = 0; i < names.size(); ++i)
        if (!index.emplace(names[i], static_cast<Index>(i)).second) fail(what + " '" + names[i] + "' is listed twice");
    return index;
}

Index find(const std::map<std::string, Index>& index, const std::string& name) {
    const auto it = index.find(name);
    return it == index.end() ? -1 : it->second;
}

// A rows x cols zero matrix with value * I(size) placed at (row, col): one connection pattern.
MatrixXd placed(Index rows, Index cols, Index row, Index col, Index size, double value = 1.0) {
    MatrixXd m = MatrixXd::Zero(rows, cols);
    m.block(row, col, size, size) = value * MatrixXd::Identity(size, size);
    return m;
}

void requireSize(Index actual, Index expected, const std::string& what) {
    if (actual != expected)
        fail(what + ": " + std::to_string(actual) + " where " + std::to_string(expected) + " are needed");
}

}  // namespace

StateSpace connect(const std::vector<StateSpace>& blocks, const std::vector<std::string>& externalInputs,
                   const std::vector<std::string>& externalOutputs) {
    // Which block each input and output of the appended system belongs to, for messages.
    std::vector<std::size_t> inputOwner, outputOwner;
    for (std::size_t b = 0; b < blocks.size(); ++b) {
        blocks[b].validate();
        if (blocks[b].inputCount() > 0 && blocks[b].inputs.empty())
            fail("connect: block #" + std::to_string(b) + " has unnamed inputs");
        if (blocks[b].outputCount() > 0 && blocks[b].outputs.empty())
            fail("connect: block #" + std::to_string(b) + " has unnamed outputs");
        inputOwner.insert(inputOwner.end(), static_cast<std::size_t>(blocks[b].inputCount()), b);
        outputOwner.insert(outputOwner.end(), static_cast<std::size_t>(blocks[b].outputCount()), b);
    }
    const StateSpace open = append(blocks);
    std::map<std::string, Index> signals;
    for (std::size_t k = 0; k < open.outputs.size(); ++k) {
        const auto [it, fresh] = signals.emplace(open.outputs[k], static_cast<Index>(k));
        if (!fresh)
            fail("connect: signal '" + open.outputs[k] + "' is an output of block #" +
                 std::to_string(outputOwner[static_cast<std::size_t>(it->second)]) + " and of block #" +
                 std::to_string(outputOwner[k]));
    }
    const auto external = indexNames(externalInputs, "connect: external input");
    for (const auto& [name, l] : external)
        if (signals.count(name))
            fail("connect: external input '" + name + "' is also an output of block #" +
                 std::to_string(outputOwner[static_cast<std::size_t>(signals[name])]));
    indexNames(externalOutputs, "connect: external output");

    const Index m = open.inputCount(), p = open.outputCount();
    const auto nw = static_cast<Index>(externalInputs.size()), nz = static_cast<Index>(externalOutputs.size());
    MatrixXd F = MatrixXd::Zero(m, p), G = MatrixXd::Zero(m, nw);
    for (Index j = 0; j < m; ++j) {
        const auto& name = open.inputs[static_cast<std::size_t>(j)];
        if (const Index k = find(signals, name); k >= 0) F(j, k) = 1.0;
        else if (const Index l = find(external, name); l >= 0) G(j, l) = 1.0;
        else
            fail("connect: input '" + name + "' of block #" + std::to_string(inputOwner[static_cast<std::size_t>(j)]) +
                 " is not driven: it is neither a block output nor an external input");
    }
    MatrixXd H = MatrixXd::Zero(nz, p), J = MatrixXd::Zero(nz, nw);
    for (Index r = 0; r < nz; ++r) {
        const auto& name = externalOutputs[static_cast<std::size_t>(r)];
        if (const Index k = find(signals, name); k >= 0) H(r, k) = 1.0;
        else if (const Index l = find(external, name); l >= 0) J(r, l) = 1.0;
        else fail("connect: external output '" + name + "' is not a signal of the blocks");
    }
    StateSpace result = closeLoop(open, F, G, H, J);
    result.inputs = externalInputs;
    result.outputs = externalOutputs;
    return result;
}

StateSpace series(const StateSpace& first, const StateSpace& second) {
    const StateSpace open = append({first, second});
    const Index m1 = first.inputCount(), p1 = first.outputCount(), p2 = second.outputCount();
    requireSize(second.inputCount(), p1, "series: the second system's inputs for the first's outputs");
    const Index m = open.inputCount(), p = open.outputCount();
    StateSpace result = closeLoop(open, placed(m, p, m1, 0, p1), placed(m, m1, 0, 0, m1), placed(p2, p, 0, p1, p2),
                                  MatrixXd::Zero(p2, m1));
    result.inputs = first.inputs;
    result.outputs = second.outputs;
    return result;
}

StateSpace parallel(const StateSpace& a, const StateSpace& b) {
    requireSize(b.inputCount(), a.inputCount(), "parallel: inputs of the second system");
    requireSize(b.outputCount(), a.outputCount(), "parallel: outputs of the second system");
    const StateSpace open = append({a, b});
    const Index m = a.inputCount(), p = a.outputCount();
    MatrixXd G(2 * m, m), H(p, 2 * p);
    G << MatrixXd::Identity(m, m), MatrixXd::Identity(m, m);
    H << MatrixXd::Identity(p, p), MatrixXd::Identity(p, p);
    StateSpace result = closeLoop(open, MatrixXd::Zero(2 * m, 2 * p), G, H, MatrixXd::Zero(p, m));
    result.inputs = a.inputs;
    result.outputs = a.outputs;
    return result;
}

StateSpace feedback(const StateSpace& G, const StateSpace& K, double sign) {
    const Index m = G.inputCount(), p = G.outputCount();
    requireSize(K.inputCount(), p, "feedback: controller inputs for the plant outputs");
    requireSize(K.outputCount(), m, "feedback: controller outputs for the plant inputs");
    const StateSpace open = append({G, K});  // inputs [uG; uK], outputs [yG; yK]
    const MatrixXd F = placed(m + p, p + m, 0, p, m, sign) + placed(m + p, p + m, m, 0, p);
    StateSpace result = closeLoop(open, F, placed(m + p, m, 0, 0, m), placed(p, p + m, 0, 0, p), MatrixXd::Zero(p, m));
    result.inputs = G.inputs;
    result.outputs = G.outputs;
    return result;
}

StateSpace lowerLft(const StateSpace& P, const StateSpace& K, int nMeasurements, int nControls) {
    const Index nu = nControls, ny = nMeasurements;
    if (nu < 0 || ny < 0 || nu > P.inputCount() || ny > P.outputCount())
        fail("lowerLft: " + std::to_string(ny) + " measurements and " + std::to_string(nu) +
             " controls do not fit a plant with " + std::to_string(P.outputCount()) + " outputs and " +
             std::to_string(P.inputCount()) + " inputs");
    requireSize(K.inputCount(), ny, "lowerLft: controller inputs for the measurements");
    requireSize(K.outputCount(), nu, "lowerLft: controller outputs for the controls");
    const Index nw = P.inputCount() - nu, nz = P.outputCount() - ny;
    const StateSpace open = append({P, K});  // inputs [w; u; y into K], outputs [z; y; u from K]
    const Index m = open.inputCount(), p = open.outputCount();
    const MatrixXd F = placed(m, p, nw, nz + ny, nu) + placed(m, p, nw + nu, nz, ny);
    StateSpace result = closeLoop(open, F, placed(m, nw, 0, 0, nw), placed(nz, p, 0, 0, nz), MatrixXd::Zero(nz, nw));
    if (!P.inputs.empty()) result.inputs.assign(P.inputs.begin(), P.inputs.begin() + nw);
    if (!P.outputs.empty()) result.outputs.assign(P.outputs.begin(), P.outputs.begin() + nz);
    return result;
}

StateSpace selectSignals(const StateSpace& sys, const std::vector<std::string>& outputs,
                         const std::vector<std::string>& inputs) {
    sys.validate();
    auto indices = [](const std::vector<std::string>& all, const std::vector<std::string>& wanted, const char* what) {
        const auto index = indexNames(all, std::string("selectSignals: system ") + what);
        std::vector<Index> picked;
        for (const auto& name : wanted) {
            const Index i = find(index, name);
            if (i < 0) fail(std::string("selectSignals: the system has no ") + what + " '" + name + "'");
            picked.push_back(i);
        }
        return picked;
    };
    const auto rows = indices(sys.outputs, outputs, "output");
    const auto cols = indices(sys.inputs, inputs, "input");
    StateSpace sub;
    sub.sampleTime = sys.sampleTime;
    sub.A = sys.A;
    sub.B = sys.B(Eigen::all, cols);
    sub.C = sys.C(rows, Eigen::all);
    sub.D = sys.D(rows, cols);
    sub.inputs = inputs;
    sub.outputs = outputs;
    return sub;
}

}  // namespace avcosim::lti
