// Each controller unit, run through its packed FMU in a known FIR loop, gives sample for sample
// the control of the core filter called directly with the same inputs; and the loop converges.
#include "tests/adaptive_units/unit_harness.hpp"

#include "core/adaptive/feedback_fxlms.hpp"
#include "core/adaptive/feedback_transform_domain_fxlms.hpp"
#include "core/adaptive/fxlms.hpp"
#include "core/adaptive/path_contribution.hpp"
#include "core/adaptive/rls_feedforward.hpp"
#include "core/adaptive/transform_domain_fxlms.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace avcosim::adaptive_units_test {
namespace {

struct LoopResult {
    double maxDifference = 0.0;   // |u unit - u core| over the run
    double firstPower = 0.0, lastPower = 0.0;  // mean square residual, first and last 1000 samples
};

// e(n) = d(n) + (S u)(n), x(n) = d(n) + (F u)(n); the unit and `core` both get x(n), e(n).
LoopResult runLoop(importer::Instance& unit, bool takesReference, const std::vector<double>& coupling,
                   const std::function<double(double, double)>& core, int samples) {
    adaptive::PathContribution secondary(ringingPath(), "secondary"), feedback(coupling, "coupling");
    LoopResult r;
    for (int n = 0; n < samples; ++n) {
        const double t = n * kPeriod, d = twoSines(t);
        const double e = d + secondary.predicted(), x = d + feedback.predicted();
        setReal(unit, "e", e);
        if (takesReference) setReal(unit, "x", x);
        unit.doStep(t, kPeriod);
        const double u = getReal(unit, "u");
        r.maxDifference = std::max(r.maxDifference, std::abs(u - core(x, e)));
        if (n < 1000) r.firstPower += e * e / 1000;
        if (n >= samples - 1000) r.lastPower += e * e / 1000;
        secondary.record(u);
        feedback.record(u);
    }
    return r;
}

const std::vector<double> kNoCoupling{0.0, 0.0};

TEST(AdaptiveUnits, FxlmsControllerMatchesTheCoreFilter) {
    const auto path = writeFir("fxlms_secondary", ringingPath());
    auto unit = instantiate("FxlmsController", {{"secondaryPathFile", path.string()}, {"length", "32"},
                                                {"stepSize", "0.05"}, {"normalised", "true"}});
    unit.exitInitializationMode();
    adaptive::FxLms core({.length = 32, .stepSize = 0.05, .normalised = true}, ringingPath());
    const LoopResult r = runLoop(unit, true, kNoCoupling, [&](double x, double e) { return core.step(x, e); }, 8000);
    EXPECT_LT(r.maxDifference, 1e-12);
    EXPECT_LT(r.lastPower, 1e-3 * r.firstPower) << "the loop did not converge";
}

TEST(AdaptiveUnits, FeedbackFxlmsControllerMatchesTheCoreFilter) {
    const auto path = writeFir("feedback_secondary", ringingPath());
    auto unit = instantiate("FeedbackFxlmsController", {{"secondaryPathFile", path.string()}, {"length", "32"},
                                                        {"stepSize", "0.05"}, {"normalised", "true"}});
    unit.exitInitializationMode();
    adaptive::FeedbackFxLms core({.length = 32, .stepSize = 0.05, .normalised = true}, ringingPath());
    const LoopResult r = runLoop(unit, false, kNoCoupling, [&](double, double e) { return core.step(e); }, 8000);
    EXPECT_LT(r.maxDifference, 1e-12);
    EXPECT_LT(r.lastPower, 1e-3 * r.firstPower) << "the loop did not converge";
}

// The transform-domain form observes while open: the core filter is driven the same way,
// observe(x, e) for the first kOpenSamples samples, step(x, e) after.
constexpr int kOpenSamples = 160;  // enableTime 0.1 s

std::function<double(double, double)> openThenClosed(std::function<void(double, double)> observe,
                                                     std::function<double(double, double)> step) {
    return [observe = std::move(observe), step = std::move(step), n = 0](double x, double e) mutable {
        if (n++ >= kOpenSamples) return step(x, e);
        observe(x, e);
        return 0.0;
    };
}

TEST(AdaptiveUnits, FxlmsControllerTransformDomainWithCouplingMatchesTheCoreFilter) {
    const std::vector<double> coupling{0.0, 0.3, -0.2, 0.1};
    auto unit = instantiate("FxlmsController", {{"secondaryPathFile", writeFir("td_secondary", ringingPath()).string()},
                                                {"couplingPathFile", writeFir("td_coupling", coupling).string()},
                                                {"transformDomain", "true"}, {"length", "32"}, {"stepSize", "0.5"},
                                                {"powerWindow", "400"}, {"regularisation", "0.001"},
                                                {"enableTime", "0.1"}});
    unit.exitInitializationMode();
    adaptive::TransformDomainFxLms core(
        {.length = 32, .stepSize = 0.5, .powerWindow = 400, .regularisation = 1e-3}, ringingPath(), coupling);
    const LoopResult r = runLoop(unit, true, coupling,
                                 openThenClosed([&](double x, double) { core.observe(x); },
                                                [&](double x, double e) { return core.step(x, e); }),
                                 8000);
    EXPECT_LT(r.maxDifference, 1e-12);
    EXPECT_LT(r.lastPower, 1e-6 * r.firstPower) << "the loop did not converge";
}

TEST(AdaptiveUnits, FeedbackFxlmsControllerTransformDomainMatchesTheCoreFilter) {
    auto unit = instantiate("FeedbackFxlmsController",
                            {{"secondaryPathFile", writeFir("ftd_secondary", ringingPath()).string()},
                             {"transformDomain", "true"}, {"length", "32"}, {"stepSize", "0.5"},
                             {"powerWindow", "400"}, {"regularisation", "0.001"}, {"enableTime", "0.1"}});
    unit.exitInitializationMode();
    adaptive::FeedbackTransformDomainFxLms core(
        {.length = 32, .stepSize = 0.5, .powerWindow = 400, .regularisation = 1e-3}, ringingPath());
    const LoopResult r = runLoop(unit, false, kNoCoupling,
                                 openThenClosed([&](double, double e) { core.observe(e); },
                                                [&](double, double e) { return core.step(e); }),
                                 8000);
    EXPECT_LT(r.maxDifference, 1e-12);
    EXPECT_LT(r.lastPower, 1e-6 * r.firstPower) << "the loop did not converge";
}

TEST(AdaptiveUnits, RlsFeedforwardControllerWithCouplingMatchesTheCoreFilter) {
    const std::vector<double> coupling{0.0, 0.3, -0.2, 0.1};
    const auto secondary = writeFir("rls_secondary", ringingPath());
    const auto couplingFile = writeFir("rls_coupling", coupling);
    auto unit = instantiate("RlsFeedforwardController",
                            {{"secondaryPathFile", secondary.string()}, {"couplingPathFile", couplingFile.string()},
                             {"order", "16"}, {"initialInverseCovariance", "100"}});
    unit.exitInitializationMode();
    adaptive::RlsFeedforward core({.order = 16, .forgettingFactor = 1.0, .initialInverseCovariance = 100},
                                  ringingPath(), coupling, adaptive::RlsAlgorithm::fast);  // the unit's default
    const LoopResult r = runLoop(unit, true, coupling, [&](double x, double e) { return core.step(x, e); }, 4000);
    EXPECT_LT(r.maxDifference, 1e-9);
    EXPECT_LT(r.lastPower, 1e-4 * r.firstPower) << "the loop did not converge";
}

TEST(AdaptiveUnits, ControllerIsOpenLoopBeforeItsEnableTime) {
    const auto path = writeFir("enable_secondary", ringingPath());
    auto unit = instantiate("FxlmsController", {{"secondaryPathFile", path.string()}, {"enableTime", "0.5"},
                                                {"normalised", "true"}, {"stepSize", "0.05"}});
    unit.exitInitializationMode();
    double before = 0.0, after = 0.0;
    for (int n = 0; n < 1600; ++n) {
        setReal(unit, "x", twoSines(n * kPeriod));
        setReal(unit, "e", twoSines(n * kPeriod));
        unit.doStep(n * kPeriod, kPeriod);
        (n * kPeriod < 0.5 - 0.5 * kPeriod ? before : after) += std::abs(getReal(unit, "u"));
    }
    EXPECT_EQ(before, 0.0);
    EXPECT_GT(after, 0.0);
}

}  // namespace
}  // namespace avcosim::adaptive_units_test
