#include "core/robust/central_controller.hpp"

#include "core/robust/slicot.hpp"
#include "core/robust/stability.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace avcosim::robust {

PlantPartition partitionPlant(const lti::StateSpace& P, int nMeasurements, int nControls) {
    requireContinuous(P, "H-infinity synthesis");
    PlantPartition part;
    part.controls = nControls;
    part.measurements = nMeasurements;
    part.disturbances = P.B.cols() - nControls;
    part.errors = P.C.rows() - nMeasurements;
    auto fail = [](const std::string& what) { throw std::invalid_argument("generalized plant: " + what); };
    if (nControls < 1 || nMeasurements < 1) fail("needs at least one control and one measurement");
    if (part.disturbances < 1) fail("needs at least one disturbance input besides the " + std::to_string(nControls) + " controls");
    if (part.errors < 1) fail("needs at least one error output besides the " + std::to_string(nMeasurements) + " measurements");
    if (part.controls > part.errors)
        fail(std::to_string(part.controls) + " controls but only " + std::to_string(part.errors) +
             " errors: D12 cannot have full column rank");
    if (part.measurements > part.disturbances)
        fail(std::to_string(part.measurements) + " measurements but only " + std::to_string(part.disturbances) +
             " disturbances: D21 cannot have full row rank");
    if (P.states() == 0) fail("a static plant has no state to design a dynamic controller on");
    if (!P.A.allFinite() || !P.B.allFinite() || !P.C.allFinite() || !P.D.allFinite())
        fail("NaN or infinite entries");
    return part;
}

namespace {

// Minimal SB10FD workspace: the upper bound given in its documentation, in Q = max(M1, M2, NP1, NP2).
Int sb10fdWorkspace(Int n, Int q) {
    const Int riccati = std::max<Int>(2 * q, 3 * n * n + std::max<Int>(2 * n * q, 10 * n * n + 12 * n + 5));
    const Int controllerPart = q * (3 * n + 3 * q + std::max<Int>(2 * n, 4 * q + std::max(n, q)));
    const Int tail = 2 * n * (n + 2 * q) + std::max<Int>(1, std::max<Int>(4 * q * q + riccati, controllerPart));
    return 2 * q * (3 * q + 2 * n) +
           std::max({Int{1}, (n + q) * (n + q + 6), q * (q + std::max({n, q, Int{5}}) + 1), tail});
}

std::vector<std::string> tailNames(const std::vector<std::string>& names, Eigen::Index count) {
    if (names.empty()) return {};
    return {names.end() - count, names.end()};
}

}  // namespace

CentralController centralController(const lti::StateSpace& P, int nMeasurements, int nControls, double gamma) {
    using namespace slicot;
    const PlantPartition part = partitionPlant(P, nMeasurements, nControls);
    if (!(gamma > 0.0)) throw std::invalid_argument("centralController: gamma must be positive");
    const Int n = static_cast<Int>(P.states()), m = static_cast<Int>(P.B.cols()), np = static_cast<Int>(P.C.rows());
    const Int ncon = nControls, nmeas = nMeasurements;
    const Int q = static_cast<Int>(std::max({part.disturbances, part.controls, part.errors, part.measurements}));
    Eigen::MatrixXd a = fortranCopy(P.A), b = fortranCopy(P.B), c = fortranCopy(P.C), d = fortranCopy(P.D);
    Eigen::MatrixXd ak = fortranBuffer(n, n), bk = fortranBuffer(n, nmeas), ck = fortranBuffer(ncon, n),
                    dk = fortranBuffer(ncon, nmeas);
    const Int lda = leading(n), ldb = leading(n), ldc = leading(np), ldd = leading(np);
    const Int ldak = leading(n), ldbk = leading(n), ldck = leading(ncon), lddk = leading(ncon);
    const double tol = 0.0;  // SB10FD's default sqrt(eps) for the transformation conditioning
    const Int ldwork = sb10fdWorkspace(n, q) + 64;
    std::vector<Int> iwork(std::max<Int>(2 * std::max({n, m - ncon, np - nmeas, ncon, nmeas}), n * n));
    std::vector<double> dwork(ldwork);
    std::vector<Logical> bwork(2 * n);
    CentralController result;
    Int info = 0;
    sb10fd_(&n, &m, &np, &ncon, &nmeas, &gamma, a.data(), &lda, b.data(), &ldb, c.data(), &ldc, d.data(), &ldd,
            ak.data(), &ldak, bk.data(), &ldbk, ck.data(), &ldck, dk.data(), &lddk, result.rcond.data(), &tol,
            iwork.data(), dwork.data(), &ldwork, bwork.data(), &info);
    switch (info) {
        case 0: break;
        case 6: result.reason = "gamma too small: the controller is not admissible"; return result;
        case 7: result.reason = "the X Riccati equation has no stabilizing positive semidefinite solution"; return result;
        case 8: result.reason = "the Y Riccati equation has no stabilizing positive semidefinite solution"; return result;
        case 1:
            throw std::invalid_argument(
                "H-infinity synthesis: [A - jwI, B2; C1, D12] loses full column rank on the imaginary axis "
                "(SB10FD INFO 1): the controls-to-errors channel has an invariant zero at some s = jw; "
                "weight the errors so that no mode or zero on the axis is hidden from them");
        case 2:
            throw std::invalid_argument(
                "H-infinity synthesis: [A - jwI, B1; C2, D21] loses full row rank on the imaginary axis "
                "(SB10FD INFO 2): the disturbances-to-measurements channel has an invariant zero at some "
                "s = jw; make sure every measured mode on the axis is excited by a disturbance");
        case 3:
            throw std::invalid_argument(
                "H-infinity synthesis: D12 (controls -> errors) is not of full column rank (SB10FD INFO 3): "
                "every control must appear directly in an error output, e.g. through a control weight");
        case 4:
            throw std::invalid_argument(
                "H-infinity synthesis: D21 (disturbances -> measurements) is not of full row rank (SB10FD "
                "INFO 4): every measurement must be corrupted directly by a noise input");
        default:
            checkInfo("SB10FD", info,
                      {{5, "the SVD of [A B2; C1 D12], [A B1; C2 D21], D12 or D21 did not converge"},
                       {9, "the determinant of I + Tu*D11HAT*Ty*D22 is zero"}});
    }
    result.admissible = true;
    lti::StateSpace& K = result.controller;
    K.A = ak.topLeftCorner(n, n);
    K.B = bk.topLeftCorner(n, nmeas);
    K.C = ck.topLeftCorner(ncon, n);
    K.D = dk.topLeftCorner(ncon, nmeas);
    K.inputs = tailNames(P.outputs, nmeas);
    K.outputs = tailNames(P.inputs, ncon);
    return result;
}

}  // namespace avcosim::robust
