// The peak over frequency of robust-performance mixed mu (AB13MD's bound) of a packed design: never
// exceeded, beyond a relative 1e-3, on 2000 log-spaced frequencies from a decade below the study's
// grid to a decade above it, nor on 200 random ones; and at least the grid's own peak. The
// truncated mixed design only: each design costs about 20 s here (2200 AB13MD calls), and the
// search is the same for every loop.
#include "core/lti/state_space_json.hpp"
#include "core/robust/robust_margins.hpp"
#include "core/robust_problem/analysis_grid.hpp"
#include "core/robust_problem/generalized_plant.hpp"
#include "core/robust_problem/uncertain_plant.hpp"
#include "tests/robust_study/study_structure.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace avcosim::robust_problem {
namespace {

using testing::robustStudyStructure;

lti::StateSpace design(const std::string& key) {
    return lti::readStateSpaceJson(std::string(ROBUST_DESIGNS_DIR) + "/" + key + ".json");
}

class PeakOverFrequency : public ::testing::TestWithParam<const char*> {};

TEST_P(PeakOverFrequency, IsNotExceededByADenseOrRandomSample) {
    const robust::UncertainSystem loop =
        uncertainGeneralizedPlant(robustStudyStructure(), studyParameters()).closeLoop(design(GetParam()), kMeasurements, kControls);
    const std::vector<double> grid = analysisGrid(generalizedPlant(robustStudyStructure()));
    // Upper bounds only: the lower bound's search is held by tests/robust (mu_peak_test).
    const robust::MuAnalysis onGrid = robust::robustPerformance(loop, grid, robust::RealParameters::AsReal, false);
    const robust::MuPeak peak = robust::robustPerformancePeak(loop, onGrid);
    EXPECT_GE(peak.upper, onGrid.peakUpper);
    EXPECT_GT(peak.evaluations, 0);

    std::vector<double> dense;
    const double from = std::log10(grid.front() / 10.0), to = std::log10(grid.back() * 10.0);
    for (int i = 0; i < 2000; ++i) dense.push_back(std::pow(10.0, from + (to - from) * i / 1999.0));
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> exponent(from, to);
    for (int i = 0; i < 200; ++i) dense.push_back(std::pow(10.0, exponent(rng)));
    const robust::MuAnalysis sampled = robust::robustPerformance(loop, dense, robust::RealParameters::AsReal, false);
    EXPECT_LE(sampled.peakUpper, peak.upper * (1 + 1e-3))
        << GetParam() << ": " << sampled.peakUpper << " at " << sampled.peakUpperFrequency << " rad/s above the peak "
        << peak.upper << " at " << peak.upperFrequency << " rad/s";
}

INSTANTIATE_TEST_SUITE_P(Designs, PeakOverFrequency, ::testing::Values("reduced"));

}  // namespace
}  // namespace avcosim::robust_problem
