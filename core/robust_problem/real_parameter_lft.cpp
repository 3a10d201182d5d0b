#include "robust_problem/real_parameter_lft.hpp"

#include <stdexcept>

namespace avcosim::robust_problem {

namespace {

Eigen::MatrixXd systemMatrix(const lti::StateSpace& s) {
    Eigen::MatrixXd M(s.states() + s.outputCount(), s.states() + s.inputCount());
    M << s.A, s.B, s.C, s.D;
    return M;
}

constexpr double kRankTolerance = 1e-10;
constexpr double kAffinityTolerance = 1e-9;

}  // namespace

Eigen::Index RealParameterLft::channels() const {
    Eigen::Index total = 0;
    for (const auto& p : parameters) total += p.multiplicity;
    return total;
}

RealParameterLft pullOutRealParameters(const std::function<lti::StateSpace(const std::vector<double>&)>& model,
                                       const std::vector<std::string>& names) {
    const lti::StateSpace nominal = model(std::vector<double>(names.size(), 0.0));
    const Eigen::MatrixXd M0 = systemMatrix(nominal);
    const Eigen::Index n = nominal.states(), m = nominal.inputCount(), p = nominal.outputCount();

    std::vector<Eigen::MatrixXd> left, right;  // L_i: (n + p) x r_i, R_i: r_i x (n + m)
    RealParameterLft result;
    for (std::size_t i = 0; i < names.size(); ++i) {
        std::vector<double> deltas(names.size(), 0.0);
        deltas[i] = 1.0;
        const lti::StateSpace up = model(deltas);
        deltas[i] = -1.0;
        const lti::StateSpace down = model(deltas);
        if (systemMatrix(up).rows() != M0.rows() || systemMatrix(up).cols() != M0.cols() ||
            systemMatrix(down).rows() != M0.rows() || systemMatrix(down).cols() != M0.cols())
            throw std::invalid_argument("pullOutRealParameters: parameter " + names[i] + " changes the model's dimensions");
        const Eigen::MatrixXd change = systemMatrix(up) - M0;
        const double scale = std::max(1.0, M0.norm());
        if ((systemMatrix(down) - M0 + change).norm() > kAffinityTolerance * scale)
            throw std::invalid_argument("pullOutRealParameters: the model is not affine in " + names[i] +
                                        " (its change at -1 is not the opposite of its change at +1)");
        const Eigen::JacobiSVD<Eigen::MatrixXd> svd(change, Eigen::ComputeThinU | Eigen::ComputeThinV);
        const Eigen::VectorXd s = svd.singularValues();
        const Eigen::Index rank = s.size() == 0 || s(0) == 0.0 ? 0 : (s.array() > kRankTolerance * s(0)).count();
        if (rank == 0) throw std::invalid_argument("pullOutRealParameters: the model does not depend on " + names[i]);
        const Eigen::VectorXd root = s.head(rank).cwiseSqrt();
        left.push_back(svd.matrixU().leftCols(rank) * root.asDiagonal());
        right.push_back(root.asDiagonal() * svd.matrixV().leftCols(rank).transpose());
        result.parameters.push_back({names[i], rank});
    }

    const Eigen::Index r = result.channels();
    lti::StateSpace& lft = result.lft;
    lft.A = nominal.A;
    lft.B.setZero(n, r + m);
    lft.C.setZero(r + p, n);
    lft.D.setZero(r + p, r + m);
    lft.B.rightCols(m) = nominal.B;
    lft.C.bottomRows(p) = nominal.C;
    lft.D.bottomRightCorner(p, m) = nominal.D;
    Eigen::Index at = 0;
    for (std::size_t i = 0; i < names.size(); ++i) {
        const Eigen::Index ri = result.parameters[i].multiplicity;
        lft.B.middleCols(at, ri) = left[i].topRows(n);
        lft.D.block(r, at, p, ri) = left[i].bottomRows(p);
        lft.C.middleRows(at, ri) = right[i].leftCols(n);
        lft.D.block(at, r, ri, m) = right[i].rightCols(m);
        for (Eigen::Index k = 1; k <= ri; ++k) {
            lft.inputs.push_back(names[i] + "_w" + std::to_string(k));
            lft.outputs.push_back(names[i] + "_z" + std::to_string(k));
        }
        at += ri;
    }
    lft.inputs.insert(lft.inputs.end(), nominal.inputs.begin(), nominal.inputs.end());
    lft.outputs.insert(lft.outputs.end(), nominal.outputs.begin(), nominal.outputs.end());
    lft.validate();
    return result;
}

}  // namespace avcosim::robust_problem
