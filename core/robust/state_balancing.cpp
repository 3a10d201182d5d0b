#include "core/robust/state_balancing.hpp"

#include "core/robust/slicot.hpp"

#include <stdexcept>
#include <vector>

namespace avcosim::robust {

lti::StateSpace balancedStates(const lti::StateSpace& sys) {
    using namespace slicot;
    if (!sys.A.allFinite() || !sys.B.allFinite() || !sys.C.allFinite())
        throw std::invalid_argument("balancedStates: the system has NaN or infinite entries");
    if (sys.states() == 0) return sys;
    const Int n = static_cast<Int>(sys.states()), m = static_cast<Int>(sys.B.cols()), p = static_cast<Int>(sys.C.rows());
    Eigen::MatrixXd a = fortranCopy(sys.A), b = fortranCopy(sys.B), c = fortranCopy(sys.C);
    const Int lda = leading(n), ldb = leading(n), ldc = leading(p);
    double maxReduction = 0.0;  // SLICOT's default (10)
    std::vector<double> scale(n);
    Int info = 0;
    tb01id_("A", &n, &m, &p, &maxReduction, a.data(), &lda, b.data(), &ldb, c.data(), &ldc, scale.data(), &info, 1);
    checkInfo("TB01ID", info, {});
    lti::StateSpace balanced = sys;
    balanced.A = a.topLeftCorner(n, n);
    balanced.B = b.topLeftCorner(n, m);
    balanced.C = c.topLeftCorner(p, n);
    return balanced;
}

}  // namespace avcosim::robust
