#include "core/comparison_design/sampled_loop.hpp"

#include "core/lti/interconnect.hpp"

#include <Eigen/Eigenvalues>
#include <stdexcept>

namespace avcosim::comparison_design {

double sampledLoopSpectralRadius(const lti::StateSpace& plant, const std::string& control,
                                 const std::vector<std::string>& measurements, const lti::StateSpace& controller,
                                 double h) {
    if (controller.outputCount() != 1 || controller.inputCount() != Eigen::Index(measurements.size()))
        throw std::invalid_argument("sampled loop: the controller must map the " +
                                    std::to_string(measurements.size()) + " measurements to one control");
    const lti::StateSpace path = lti::selectSignals(plant, measurements, {control});
    if (!path.D.isZero(0.0))
        throw std::invalid_argument("sampled loop: the control '" + control + "' reaches a measurement directly");
    const lti::StateSpace p = lti::discretizeZoh(path, h), k = lti::discretizeZoh(controller, h);
    const Eigen::Index np = p.states(), nk = k.states();
    // Plant step: xp' = Ad xp + Bd u with u = Ck xk + Dk C xp (measurements of the plant state at t_n).
    Eigen::MatrixXd plantRow(np, np + nk);
    plantRow << p.A + p.B * k.D * p.C, p.B * k.C;
    // Controller step over the same interval with y(t_n+1) = C xp' held.
    Eigen::MatrixXd controllerRow = k.B * p.C * plantRow;
    controllerRow.rightCols(nk) += k.A;
    Eigen::MatrixXd loop(np + nk, np + nk);
    loop << plantRow, controllerRow;
    return loop.eigenvalues().cwiseAbs().maxCoeff();
}

}  // namespace avcosim::comparison_design
