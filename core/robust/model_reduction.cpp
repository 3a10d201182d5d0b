#include "core/robust/model_reduction.hpp"

#include "core/lti/stability.hpp"
#include "core/robust/slicot.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace avcosim::robust {

namespace {

// Poles outside the stability region (Re >= 0, or |z| >= 1), refusing those on its boundary
// where stable and unstable parts cannot be separated.
int unstableCount(const lti::StateSpace& sys) {
    int count = 0;
    for (const auto& p : lti::poles(sys)) {
        const double distance = sys.isDiscrete() ? std::abs(p) - 1.0 : p.real();
        if (std::abs(distance) <= 1e-10 * (1.0 + std::abs(p)))
            throw std::invalid_argument("balancedTruncation: a pole lies on the stability boundary");
        if (distance > 0.0) ++count;
    }
    return count;
}

}  // namespace

ReducedModel balancedTruncation(const lti::StateSpace& sys, int order) {
    using namespace slicot;
    sys.validate();
    const Eigen::Index states = sys.states();
    if (order < 0 || order > states)
        throw std::invalid_argument("balancedTruncation: order " + std::to_string(order) + " outside [0, " +
                                    std::to_string(states) + "]");
    ReducedModel result;
    result.system = sys;
    if (states == 0) return result;
    if (!sys.A.allFinite() || !sys.B.allFinite() || !sys.C.allFinite())
        throw std::invalid_argument("balancedTruncation: non-finite matrices");
    result.unstableStates = unstableCount(sys);
    if (order < result.unstableStates)
        throw std::invalid_argument("balancedTruncation: order " + std::to_string(order) + " is below the " +
                                    std::to_string(result.unstableStates) + " unstable states, which are kept");

    const Int n = static_cast<Int>(states), m = static_cast<Int>(sys.inputCount()), p = static_cast<Int>(sys.outputCount());
    Int nr = order, ns = n, iwarn = 0, info = 0;
    Eigen::MatrixXd a = fortranCopy(sys.A), b = fortranCopy(sys.B), c = fortranCopy(sys.C);
    const Int lda = leading(n), ldb = leading(n), ldc = leading(p);
    Eigen::VectorXd hsv = Eigen::VectorXd::Zero(n);
    const double tol = 0.0;
    const Int ldwork = std::max<Int>(1, n * (2 * n + std::max({n, m, p}) + 5) + n * (n + 1) / 2) + 64 * n;
    std::vector<double> dwork(ldwork);
    std::vector<Int> iwork(n + 1);
    const char* dico = sys.isDiscrete() ? "D" : "C";
    if (result.unstableStates == 0) {
        ab09ad_(dico, "B", "S", "F", &n, &m, &p, &nr, a.data(), &lda, b.data(), &ldb, c.data(), &ldc, hsv.data(), &tol,
                iwork.data(), dwork.data(), &ldwork, &iwarn, &info, 1, 1, 1, 1);
        checkInfo("AB09AD", info,
                  {{1, "the reduction of A to real Schur form failed"},
                   {2, "A is not stable"},
                   {3, "the computation of the Hankel singular values failed"}});
    } else {
        const double alpha = sys.isDiscrete() ? 1.0 : 0.0;
        ab09md_(dico, "B", "S", "F", &n, &m, &p, &nr, &alpha, a.data(), &lda, b.data(), &ldb, c.data(), &ldc, &ns,
                hsv.data(), &tol, iwork.data(), dwork.data(), &ldwork, &iwarn, &info, 1, 1, 1, 1);
        checkInfo("AB09MD", info,
                  {{1, "the computation of the ordered real Schur form of A failed"},
                   {2, "the stable and unstable parts could not be separated (very close eigenvalues)"},
                   {3, "the computation of the Hankel singular values failed"}});
    }
    result.hankelSingularValues = hsv.head(ns);
    const Int keptStable = nr - result.unstableStates;
    result.errorBound = 2.0 * result.hankelSingularValues.tail(ns - keptStable).sum();
    result.system.A = a.topLeftCorner(nr, nr);
    result.system.B = b.topRows(nr);
    result.system.C = c.topLeftCorner(p, nr);
    return result;
}

lti::StateSpace reduceOrder(const lti::StateSpace& sys, int order) { return balancedTruncation(sys, order).system; }

}  // namespace avcosim::robust
