#include "core/robust/slicot.hpp"

namespace avcosim::robust::slicot {

namespace {
std::string describe(const std::string& routine, int info, const std::string& explanation) {
    return routine + " failed (INFO = " + std::to_string(info) + "): " + explanation;
}
}  // namespace

SlicotError::SlicotError(std::string routine, int info, const std::string& explanation)
    : std::runtime_error(describe(routine, info, explanation)), routine_(std::move(routine)), info_(info) {}

void checkInfo(const char* routine, int info, const InfoMeanings& meanings) {
    if (info == 0) return;
    if (info < 0)
        throw SlicotError(routine, info,
                          "argument " + std::to_string(-info) +
                              " had an illegal value (a defect of the calling wrapper)");
    const auto it = meanings.find(info);
    throw SlicotError(routine, info, it != meanings.end() ? it->second : "undocumented error code");
}

Eigen::MatrixXd fortranCopy(const Eigen::MatrixXd& m) {
    Eigen::MatrixXd copy = Eigen::MatrixXd::Zero(leading(m.rows()), leading(m.cols()));
    copy.topLeftCorner(m.rows(), m.cols()) = m;
    return copy;
}

Eigen::MatrixXd fortranBuffer(Eigen::Index rows, Eigen::Index cols) {
    return Eigen::MatrixXd::Zero(leading(rows), leading(cols));
}

}  // namespace avcosim::robust::slicot
