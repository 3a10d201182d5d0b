#include "core/lti/loop_closure.hpp"

#include <stdexcept>

namespace avcosim::lti {
namespace {

double commonSampleTime(const std::vector<StateSpace>& blocks) {
    double sampleTime = 0.0;
    bool dynamicSeen = false;
    for (std::size_t i = 0; i < blocks.size(); ++i) {
        if (blocks[i].isStatic()) continue;
        if (dynamicSeen && blocks[i].sampleTime != sampleTime)
            throw std::invalid_argument("append: block " + std::to_string(i) + " has sample time " +
                                        std::to_string(blocks[i].sampleTime) + ", an earlier block " +
                                        std::to_string(sampleTime) + " (0 = continuous)");
        sampleTime = blocks[i].sampleTime;
        dynamicSeen = true;
    }
    return sampleTime;
}

// Names of the outputs that feed back on themselves through direct feedthrough (D F != 0).
std::string loopSignals(const StateSpace& open, const Eigen::MatrixXd& DF) {
    const Eigen::Index p = DF.rows();
    // reach(i, j): output i depends on output j through a chain of feedthrough paths.
    Eigen::MatrixXi reach = (DF.array() != 0.0).cast<int>();
    for (Eigen::Index k = 0; k < p; ++k)
        for (Eigen::Index i = 0; i < p; ++i)
            if (reach(i, k))
                for (Eigen::Index j = 0; j < p; ++j)
                    if (reach(k, j)) reach(i, j) = 1;
    std::string names;
    for (Eigen::Index i = 0; i < p; ++i) {
        if (!reach(i, i)) continue;
        if (!names.empty()) names += ", ";
        names += open.outputs.empty() ? "output #" + std::to_string(i) : open.outputs[static_cast<std::size_t>(i)];
    }
    return names;
}

}  // namespace

StateSpace append(const std::vector<StateSpace>& blocks) {
    Eigen::Index n = 0, m = 0, p = 0;
    for (const auto& b : blocks) {
        b.validate();
        n += b.states();
        m += b.inputCount();
        p += b.outputCount();
    }
    StateSpace all;
    all.sampleTime = commonSampleTime(blocks);
    all.A = Eigen::MatrixXd::Zero(n, n);
    all.B = Eigen::MatrixXd::Zero(n, m);
    all.C = Eigen::MatrixXd::Zero(p, n);
    all.D = Eigen::MatrixXd::Zero(p, m);
    bool allInputsNamed = true, allOutputsNamed = true;
    // Eigen forms a block's address even for an empty block; in a matrix without rows or columns
    // (static blocks only: no states) that is an offset from a null pointer, undefined behaviour.
    const auto place = [](Eigen::MatrixXd& into, Eigen::Index row, Eigen::Index column, const Eigen::MatrixXd& part) {
        if (part.size() > 0) into.block(row, column, part.rows(), part.cols()) = part;
    };
    Eigen::Index i = 0, j = 0, k = 0;  // offsets of states, inputs, outputs
    for (const auto& b : blocks) {
        const auto bn = b.states(), bm = b.inputCount(), bp = b.outputCount();
        place(all.A, i, i, b.A);
        place(all.B, i, j, b.B);
        place(all.C, k, i, b.C);
        place(all.D, k, j, b.D);
        i += bn;
        j += bm;
        k += bp;
        allInputsNamed = allInputsNamed && (bm == 0 || !b.inputs.empty());
        allOutputsNamed = allOutputsNamed && (bp == 0 || !b.outputs.empty());
        all.inputs.insert(all.inputs.end(), b.inputs.begin(), b.inputs.end());
        all.outputs.insert(all.outputs.end(), b.outputs.begin(), b.outputs.end());
    }
    // Names are kept only when they can still be matched to columns and rows.
    if (!allInputsNamed) all.inputs.clear();
    if (!allOutputsNamed) all.outputs.clear();
    return all;
}

StateSpace closeLoop(const StateSpace& open, const Eigen::MatrixXd& F, const Eigen::MatrixXd& G,
                     const Eigen::MatrixXd& H, const Eigen::MatrixXd& J) {
    open.validate();
    const auto m = open.inputCount(), p = open.outputCount();
    if (F.rows() != m || F.cols() != p || G.rows() != m || H.cols() != p || J.rows() != H.rows() ||
        J.cols() != G.cols())
        throw std::invalid_argument("closeLoop: connection matrices do not match a system with " +
                                    std::to_string(m) + " inputs and " + std::to_string(p) + " outputs");
    const Eigen::MatrixXd DF = open.D * F;
    const Eigen::MatrixXd loop = Eigen::MatrixXd::Identity(p, p) - DF;
    Eigen::FullPivLU<Eigen::MatrixXd> lu(loop);
    if (p > 0 && (!lu.isInvertible() || lu.rcond() < 1e-12))
        throw std::invalid_argument("algebraic loop through " + loopSignals(open, DF) +
                                    " is not well-posed: I - D*F is singular");
    // y = E (C x + D G w) with E = (I - D F)^-1. Eigen's solve of an empty right-hand side (no
    // states, or no outer inputs) binds a reference to its null data, undefined behaviour.
    const auto solve = [&](const Eigen::MatrixXd& rhs) -> Eigen::MatrixXd {
        if (rhs.size() == 0) return Eigen::MatrixXd(p, rhs.cols());
        return lu.solve(rhs);
    };
    const Eigen::MatrixXd EC = solve(open.C);
    const Eigen::MatrixXd EDG = solve(open.D * G);
    StateSpace closed;
    closed.sampleTime = open.sampleTime;
    closed.A = open.A + open.B * F * EC;
    closed.B = open.B * G + open.B * F * EDG;
    closed.C = H * EC;
    closed.D = H * EDG + J;
    return closed;
}

}  // namespace avcosim::lti
