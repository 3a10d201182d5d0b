#include "tests/fuzz/small_design_record.hpp"

namespace avcosim::fuzz {

namespace {
// u = -am2 + 0.5 am3 through one state: the shape of the study's controllers, am2, am3 -> u.
lti::StateSpace tinyController() {
    lti::StateSpace k;
    k.A = Eigen::MatrixXd::Constant(1, 1, -2.0);
    k.B = Eigen::MatrixXd::Ones(1, 2);
    k.C = Eigen::MatrixXd::Ones(1, 1);
    k.D = (Eigen::MatrixXd(1, 2) << -1.0, 0.5).finished();
    k.inputs = {"am2", "am3"};
    k.outputs = {"u"};
    return k;
}
}  // namespace

robust_problem::RobustDesigns smallDesignRecord() {
    using namespace robust_problem;
    RobustDesigns designs;
    designs.hinf.controller = tinyController();
    designs.hinf.seconds = 0.25;
    DkRun run{"mu_complex", "MuController", "dk_log.csv"};
    run.result.controller = tinyController();
    run.result.mu = 1.125;
    run.result.log = {{0, 1.95, 1.48, 1.71, 3.75, 13, {}, 0.0, true, 13.5}, {1, 1.125, 0.01, 1.125, 1.14, 99, {4, 4, 6}, 0.1, true, 66.9}};
    run.result.stopReason = "peak mu improved by less than the relative tolerance";
    run.seconds = 80.4;
    designs.dkRuns.push_back(run);
    ReducedDesign reduced{"reduced", "MixedMuReducedController", "mu_complex", "reduction_curve.csv"};
    reduced.curve.points = {{2, 0.9, true, 0.85}, {1, 1.2, true}};
    reduced.curve.smallestRobustOrder = 2;
    reduced.order = 2;
    reduced.choice = "smallest order with mixed mu < 1";
    designs.reductions.push_back(reduced);
    designs.controllers = {{"hinf", "H-infinity", "HinfController", tinyController(), 0.25},
                           {"mu_complex", "complex mu", "MuController", tinyController(), 80.4},
                           {"reduced", "reduced mixed mu", "MixedMuReducedController", tinyController(), 1.5}};
    return designs;
}

}  // namespace avcosim::fuzz
