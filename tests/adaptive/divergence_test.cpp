// Every filter reports a divergence or a non-finite input with a message, holds its output at
// zero and stops adapting: no NaN ever leaves it.
#include "core/adaptive/feedback_fxlms.hpp"
#include "core/adaptive/fxlms.hpp"
#include "core/adaptive/nlms.hpp"
#include "core/adaptive/rls_feedforward.hpp"
#include "tests/adaptive/known_systems.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace avcosim::adaptive;

TEST(Divergence, NlmsWithAStepFarTooLargeIsReportedAndHeldAtZero) {
    const auto h = known::decayingResponse(32, 2, 61);
    const auto x = known::whiteNoise(5000, 62);
    const auto d = known::convolve(h, x);
    Nlms nlms({.length = 32, .stepSize = 40.0});
    for (std::size_t n = 0; n < x.size(); ++n) {
        const double e = nlms.adapt(x[n], d[n]);
        ASSERT_TRUE(std::isfinite(e)) << "sample " << n;
        ASSERT_TRUE(std::isfinite(nlms.output())) << "sample " << n;
    }
    EXPECT_EQ(nlms.status(), FilterStatus::diverged);
    EXPECT_NE(nlms.message().find("NLMS"), std::string::npos) << nlms.message();
    EXPECT_NE(nlms.message().find("beyond the bound"), std::string::npos) << nlms.message();
    const std::vector<double> frozen(nlms.weights().begin(), nlms.weights().end());
    EXPECT_EQ(nlms.adapt(1.0, 1.0), 0.0);
    EXPECT_TRUE(std::equal(frozen.begin(), frozen.end(), nlms.weights().begin()));
    nlms.reset();
    EXPECT_EQ(nlms.status(), FilterStatus::running);
    EXPECT_TRUE(nlms.message().empty());
}

TEST(Divergence, FxLmsAndFeedbackFxLmsWithAStepFarTooLargeAreReported) {
    const auto s = known::decayingResponse(16, 1, 63);
    const auto p = known::decayingResponse(30, 3, 64);
    const auto x = known::whiteNoise(5000, 65);
    const auto d = known::convolve(p, x);
    FxLms fxlms({.length = 32, .stepSize = 10.0}, s);
    FeedbackFxLms feedback({.length = 32, .stepSize = 10.0}, s);
    known::ControlPath forward(s), backward(s);
    for (std::size_t n = 0; n < x.size(); ++n) {
        const double u1 = fxlms.step(x[n], d[n] + forward.output());
        const double u2 = feedback.step(d[n] + backward.output());
        ASSERT_TRUE(std::isfinite(u1) && std::isfinite(u2)) << "sample " << n;
        forward.send(u1);
        backward.send(u2);
    }
    EXPECT_EQ(fxlms.status(), FilterStatus::diverged) << fxlms.message();
    EXPECT_EQ(feedback.status(), FilterStatus::diverged) << feedback.message();
    EXPECT_NE(fxlms.message().find("FxLMS stopped at update"), std::string::npos) << fxlms.message();
}

TEST(Divergence, NonFiniteInputsAreReportedByName) {
    Nlms nlms({.length = 4});
    nlms.adapt(1.0, std::nan(""));
    EXPECT_EQ(nlms.status(), FilterStatus::nonFiniteInput);
    EXPECT_NE(nlms.message().find("desired signal is nan"), std::string::npos) << nlms.message();

    RlsFeedforward rls({.order = 8}, {0.0, 0.5, 0.25});
    EXPECT_EQ(rls.step(INFINITY, 0.1), 0.0);
    EXPECT_EQ(rls.status(), FilterStatus::nonFiniteInput);
    EXPECT_NE(rls.message().find("reference is inf"), std::string::npos) << rls.message();
    EXPECT_EQ(rls.step(1.0, 1.0), 0.0);  // stays stopped until reset
    rls.reset();
    EXPECT_EQ(rls.status(), FilterStatus::running);
}

TEST(Divergence, RlsWithADivergingLoopIsReported) {
    // A secondary-path estimate of the wrong sign turns the RLS update into positive feedback.
    const std::vector<double> s{0.0, 1.0, 0.5};
    const std::vector<double> wrong{0.0, -1.0, -0.5};
    RlsFeedforward rls({.order = 8, .initialInverseCovariance = 1e3, .divergenceBound = 1e6}, wrong);
    known::ControlPath path(s);
    const auto x = known::whiteNoise(20000, 66);
    for (double xn : x) {
        const double u = rls.step(xn, xn + path.output());
        ASSERT_TRUE(std::isfinite(u));
        path.send(u);
    }
    EXPECT_EQ(rls.status(), FilterStatus::diverged) << rls.message();
}
