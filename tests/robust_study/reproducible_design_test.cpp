// The designs do not depend on the number of threads of the frequency sweeps, nor on the run: a
// D-K iteration on the study's plant over a coarse grid (the build's designs take minutes, this
// seconds) gives bit-identical controllers and logged figures on 1 thread, on 2 and again on 2.
// Its path goes through the parallel sweep every D-K design uses, the mu bounds (AB13MD once per
// frequency); the parallel fits of the other methods (full D, D-G) are compared on 1 and 3
// threads in tests/robust. One ulp of difference in M(jw) on one thread changes this controller.
#include "core/robust/dk_iteration.hpp"
#include "core/robust_problem/analysis_grid.hpp"
#include "core/robust_problem/generalized_plant.hpp"
#include "core/robust_problem/uncertain_plant.hpp"
#include "tests/robust/bit_identical.hpp"
#include "tests/robust_study/study_structure.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace avcosim::robust_problem {
namespace {

using robust::testing::sameBits;
using robust::testing::ThreadCount;
using testing::robustStudyStructure;

void expectSameController(const lti::StateSpace& a, const lti::StateSpace& b, const char* which) {
    EXPECT_TRUE(sameBits(a, b)) << which << ": " << a.states() << " and " << b.states() << " states";
}

void expectSameResult(const robust::DkResult& a, const robust::DkResult& b) {
    expectSameController(a.controller, b.controller, "controller");
    expectSameController(a.bestMixedController, b.bestMixedController, "best mixed controller");
    EXPECT_TRUE(sameBits(a.mu, b.mu)) << a.mu << " / " << b.mu;
    EXPECT_EQ(a.stopReason, b.stopReason);
    ASSERT_EQ(a.log.size(), b.log.size());
    for (std::size_t i = 0; i < a.log.size(); ++i) {
        SCOPED_TRACE("DK step " + std::to_string(i));
        EXPECT_TRUE(sameBits(a.log[i].muPeak, b.log[i].muPeak)) << a.log[i].muPeak << " / " << b.log[i].muPeak;
        EXPECT_TRUE(sameBits(a.log[i].muPeakFrequency, b.log[i].muPeakFrequency));
        EXPECT_TRUE(sameBits(a.log[i].gamma, b.log[i].gamma)) << a.log[i].gamma << " / " << b.log[i].gamma;
        EXPECT_TRUE(sameBits(a.log[i].scalingFitError, b.log[i].scalingFitError));
        EXPECT_EQ(a.log[i].scalingOrders, b.log[i].scalingOrders);
    }
}

robust::DkResult complexDk(std::size_t threads) {
    const ThreadCount count(threads);
    const robust::UncertainSystem plant = uncertainGeneralizedPlant(robustStudyStructure(), studyParameters());
    robust::DkOptions options;
    // 8 spaced points (14 with the plant's resonances), one D-K step after the unscaled design, a
    // coarse gamma bisection: seconds, not minutes.
    options.frequencies = analysisGrid(generalizedPlant(robustStudyStructure()), 8);
    options.maxIterations = 1;
    options.evaluateMixedMu = false;
    options.hinf.relativeGammaTolerance = 0.05;
    return robust::dkIteration(plant, kMeasurements, kControls, options);
}

TEST(ReproducibleDesign, ComplexDkIsBitIdenticalOnOneAndTwoThreadsAndFromRunToRun) {
    const robust::DkResult one = complexDk(1), two = complexDk(2), again = complexDk(2);
    ASSERT_EQ(one.log.size(), 2u) << one.stopReason;  // the unscaled design and one D-K step
    {
        SCOPED_TRACE("1 and 2 threads");
        expectSameResult(one, two);
    }
    {
        SCOPED_TRACE("two runs on 2 threads");
        expectSameResult(two, again);
    }
}

}  // namespace
}  // namespace avcosim::robust_problem
