// The four corners of (k, b) co-simulated through the packed units (DisturbanceSource,
// ThreeCartPlant, HinfController): the loop stays stable and x2 bounded over 100 s at h = 0.01 s.
#include "recorder/csv_table.hpp"
#include "robust_loop_system.hpp"
#include "stepping/run_requests.hpp"
#include "studies/closed_loop_comparison.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace avcosim::master {
namespace {

struct Corner {
    double k, b;
};

class CornerCosimulation : public ::testing::TestWithParam<Corner> {};

TEST_P(CornerCosimulation, StaysStableWithBoundedX2) {
    const Corner c = GetParam();
    RobustLoopRun run{"HinfController", std::nullopt, true, {}, 100.0};
    run.plant.stiffness.assign(4, c.k);
    run.plant.damping.assign(4, c.b);
    const auto dir = std::filesystem::path(::testing::TempDir()) /
                     ("robust_corner_" + std::to_string(c.k) + "_" + std::to_string(c.b));
    std::filesystem::create_directories(dir);
    writeRobustLoopSystem(run, dir / "loop.ssd");
    runSystemFile(dir / "loop.ssd", {{std::nullopt, 100.0, 0.01}, Algorithm::Jacobi, {}, dir / "loop.csv"});
    const CsvTable table = CsvTable::read(dir / "loop.csv");
    const auto& x2 = table.column(kRobustX2);
    ASSERT_TRUE(std::all_of(x2.begin(), x2.end(), [](double v) { return std::isfinite(v); }));
    const double early = windowedRms(table, kRobustX2, 10.0, 55.0), late = windowedRms(table, kRobustX2, 55.0, 100.0);
    // Open loop the nominal plant reaches an RMS of about 0.033 m; an unstable loop grows without bound.
    EXPECT_LT(late, 0.03) << "k = " << c.k << ", b = " << c.b;
    EXPECT_LT(late, 3.0 * early) << "x2 grows: k = " << c.k << ", b = " << c.b;
    EXPECT_LT(*std::max_element(x2.begin(), x2.end(), [](double a, double b) { return std::abs(a) < std::abs(b); }), 0.1);
    std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(KAndBRange, CornerCosimulation,
                         ::testing::Values(Corner{1.5, 0.008}, Corner{1.5, 0.012}, Corner{2.5, 0.008}, Corner{2.5, 0.012}));

}  // namespace
}  // namespace avcosim::master
