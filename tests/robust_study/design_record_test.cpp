// The robust designs' record: every figure and controller written reads back exactly (infinite
// and NaN figures included), the times and threads stay out of designs.json, and a missing or
// malformed record is refused with the file named.
#include "core/lti/state_space_json.hpp"
#include "core/robust_problem/design_record.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <unistd.h>

namespace avcosim::robust_problem {
namespace {

namespace fs = std::filesystem;

lti::StateSpace controller(double a, int states) {
    lti::StateSpace K;
    K.A = Eigen::MatrixXd::Identity(states, states) * -a;
    K.B = Eigen::MatrixXd::Constant(states, 2, 0.1 * a);
    K.C = Eigen::MatrixXd::Constant(1, states, 1.0 / 3.0);
    K.D = Eigen::MatrixXd::Constant(1, 2, -a / 7.0);
    K.inputs = {"am2", "am3"};
    K.outputs = {"u"};
    return K;
}

RobustDesigns sampleDesigns() {
    RobustDesigns d;
    d.hinf.synthesis.gamma = 0.34541234567891234;
    d.hinf.synthesis.gammaLowerBound = 0.3451;
    d.hinf.synthesis.closedLoopNormAb13dd = 0.3453;
    d.hinf.synthesis.closedLoopNormSweep = 0.34529;
    d.hinf.synthesis.peakFrequency = 1.95;
    d.hinf.synthesis.iterations = 17;
    d.hinf.seconds = 0.25;
    d.hinf.controller = controller(1.0, 3);
    DkRun run{.key = "mu_mixed", .unitName = "MixedMuController", .logFile = "dk_log_mixed.csv",
              .model = AccelerationModel::WithForceTerms, .method = robust::DkMethod::MixedMuDG,
              .seconds = 99.5, .failure = ""};
    run.result.stopReason = "mixed mu grew";
    run.result.log.push_back({.iteration = 0, .muPeak = 2.05, .muPeakFrequency = 1.48, .mixedMuPeak = 1.71,
                              .gamma = 3.75, .controllerOrder = 13, .scalingOrders = {},
                              .scalingFitError = 0.0, .closedLoopStable = true, .seconds = 3.5});
    run.result.log.push_back({.iteration = 1, .muPeak = 1.61, .muPeakFrequency = 2.1, .mixedMuPeak = 0.963,
                              .gamma = 0.883, .controllerOrder = 121, .scalingOrders = {2, 4, 1},
                              .scalingFitError = 0.024, .closedLoopStable = false, .seconds = 20.7});
    d.dkRuns.push_back(run);
    d.dkRuns.push_back({.key = "mu_complex", .unitName = "MuController", .logFile = "dk_log.csv",
                        .model = AccelerationModel::Study, .method = robust::DkMethod::ComplexMu,
                        .seconds = 1.0, .failure = "no level up to 1e6"});
    ReducedDesign r{.key = "reduced", .unitName = "MixedMuReducedController", .of = "mu_mixed",
                    .curveFile = "reduction_curve.csv", .model = AccelerationModel::Study,
                    .sweep = ReductionSweep::UpToSmallestRobust, .curve = {}, .order = 7,
                    .choice = "smallest order with mixed mu < 1"};
    r.curve.points = {{.order = 8, .muUpper = 0.87, .stable = true, .muUpperFullScalings = 0.78},
                      {.order = 7, .muUpper = 0.875, .stable = true, .muUpperFullScalings = 0.789},
                      {.order = 1, .muUpper = std::numeric_limits<double>::infinity(), .stable = false,
                       .muUpperFullScalings = std::numeric_limits<double>::quiet_NaN()}};
    r.curve.smallestRobustOrderFullScalings = 7;
    d.reductions.push_back(r);
    d.controllers = {{"hinf", "H-infinity", "HinfController", d.hinf.controller, d.hinf.seconds},
                     {"mu_mixed", "mixed mu (D-G-K)", "MixedMuController", controller(2.5, 4), 99.5,
                      AccelerationModel::WithForceTerms}};
    d.libraries = {.blas = "/usr/lib/libblas.so.3.11.0", .lapack = "/usr/lib/liblapack.so.3.11.0",
                   .slicot = "/usr/lib/libslicot.so.0.0", .dsdp = "/usr/lib/libdsdp-5.8gf.so",
                   .libm = "/usr/lib/libm.so.6", .fmaAndAvx2 = true};
    d.threads = 2;
    return d;
}

class DesignRecordTest : public ::testing::Test {
protected:
    void SetUp() override {
        folder_ = fs::temp_directory_path() / ("avcosim_design_record_test_" + std::to_string(::getpid()));
        fs::remove_all(folder_);
    }
    void TearDown() override { fs::remove_all(folder_); }
    fs::path folder_;
};

// Exact: the JSON form writes every entry with the digits that read back to the same double.
void expectSameSystem(const lti::StateSpace& a, const lti::StateSpace& b) {
    EXPECT_EQ(lti::stateSpaceToJson(a), lti::stateSpaceToJson(b));
}

TEST_F(DesignRecordTest, EveryFigureAndControllerReadsBackExactly) {
    const RobustDesigns written = sampleDesigns();
    writeDesignRecord(written, folder_);
    EXPECT_TRUE(fs::exists(folder_ / "hinf.json"));
    EXPECT_TRUE(fs::exists(folder_ / "mu_mixed.json"));
    const RobustDesigns read = readDesignRecord(folder_);

    const auto& hw = written.hinf.synthesis;
    const auto& hr = read.hinf.synthesis;
    EXPECT_EQ(hr.gamma, hw.gamma);
    EXPECT_EQ(hr.gammaLowerBound, hw.gammaLowerBound);
    EXPECT_EQ(hr.closedLoopNormAb13dd, hw.closedLoopNormAb13dd);
    EXPECT_EQ(hr.closedLoopNormSweep, hw.closedLoopNormSweep);
    EXPECT_EQ(hr.peakFrequency, hw.peakFrequency);
    EXPECT_EQ(hr.iterations, hw.iterations);
    EXPECT_EQ(read.hinf.seconds, written.hinf.seconds);
    expectSameSystem(read.hinf.controller, written.hinf.controller);

    ASSERT_EQ(read.dkRuns.size(), 2u);
    const DkRun& run = read.dkRuns[0];
    EXPECT_EQ(run.key, "mu_mixed");
    EXPECT_EQ(run.unitName, "MixedMuController");
    EXPECT_EQ(run.logFile, "dk_log_mixed.csv");
    EXPECT_EQ(run.model, AccelerationModel::WithForceTerms);
    EXPECT_EQ(run.method, robust::DkMethod::MixedMuDG);
    EXPECT_EQ(run.seconds, 99.5);
    EXPECT_EQ(run.result.stopReason, "mixed mu grew");
    ASSERT_EQ(run.result.log.size(), 2u);
    const auto& step = run.result.log[1];
    EXPECT_EQ(step.iteration, 1);
    EXPECT_EQ(step.muPeak, 1.61);
    EXPECT_EQ(step.muPeakFrequency, 2.1);
    EXPECT_EQ(step.mixedMuPeak, 0.963);
    EXPECT_EQ(step.gamma, 0.883);
    EXPECT_EQ(step.controllerOrder, 121);
    EXPECT_EQ(step.scalingOrders, (std::vector<int>{2, 4, 1}));
    EXPECT_EQ(step.scalingFitError, 0.024);
    EXPECT_FALSE(step.closedLoopStable);
    EXPECT_EQ(step.seconds, 20.7);
    EXPECT_EQ(read.dkRuns[1].failure, "no level up to 1e6");
    EXPECT_EQ(read.dkRuns[1].method, robust::DkMethod::ComplexMu);

    ASSERT_EQ(read.reductions.size(), 1u);
    const ReducedDesign& r = read.reductions[0];
    EXPECT_EQ(r.of, "mu_mixed");
    EXPECT_EQ(r.sweep, ReductionSweep::UpToSmallestRobust);
    EXPECT_EQ(r.order, 7);
    EXPECT_EQ(r.choice, "smallest order with mixed mu < 1");
    EXPECT_FALSE(r.curve.smallestRobustOrder.has_value());
    EXPECT_EQ(r.curve.smallestRobustOrderFullScalings, 7);
    ASSERT_EQ(r.curve.points.size(), 3u);
    EXPECT_EQ(r.curve.points[1].muUpperFullScalings, 0.789);
    EXPECT_TRUE(std::isinf(r.curve.points[2].muUpper) && r.curve.points[2].muUpper > 0);
    EXPECT_TRUE(std::isnan(r.curve.points[2].muUpperFullScalings));
    EXPECT_FALSE(r.curve.points[2].stable);

    ASSERT_EQ(read.controllers.size(), 2u);
    EXPECT_EQ(read.controllers[1].title, "mixed mu (D-G-K)");
    EXPECT_EQ(read.controllers[1].unitName, "MixedMuController");
    EXPECT_EQ(read.controllers[1].model, AccelerationModel::WithForceTerms);
    EXPECT_EQ(read.controllers[1].seconds, 99.5);
    expectSameSystem(read.controllers[1].controller, written.controllers[1].controller);

    EXPECT_EQ(read.libraries.blas, written.libraries.blas);
    EXPECT_EQ(read.libraries.lapack, written.libraries.lapack);
    EXPECT_EQ(read.libraries.slicot, written.libraries.slicot);
    EXPECT_EQ(read.libraries.dsdp, written.libraries.dsdp);
    EXPECT_EQ(read.libraries.libm, written.libraries.libm);
    EXPECT_TRUE(read.libraries.fmaAndAvx2);
    EXPECT_EQ(read.threads, 2u);
}

std::string contents(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

// Two runs of the same designs differ in their times and may differ in their threads: designs.json
// and the controllers stay byte-identical, design_run.json takes the difference.
TEST_F(DesignRecordTest, TimesAndThreadsStayOutOfTheDesignFiles) {
    RobustDesigns designs = sampleDesigns();
    writeDesignRecord(designs, folder_ / "first");
    designs.threads = 1;
    designs.hinf.seconds = 0.5;
    designs.dkRuns[0].seconds = 120.0;
    designs.dkRuns[0].result.log[1].seconds = 31.0;
    for (auto& c : designs.controllers) c.seconds += 1.0;
    writeDesignRecord(designs, folder_ / "second");
    for (const char* file : {"designs.json", "hinf.json", "mu_mixed.json"})
        EXPECT_EQ(contents(folder_ / "first" / file), contents(folder_ / "second" / file)) << file;
    EXPECT_NE(contents(folder_ / "first" / "design_run.json"), contents(folder_ / "second" / "design_run.json"));
    const RobustDesigns read = readDesignRecord(folder_ / "second");
    EXPECT_EQ(read.threads, 1u);
    EXPECT_EQ(read.dkRuns[0].result.log[1].seconds, 31.0);
    EXPECT_EQ(read.controllers[0].seconds, designs.controllers[0].seconds);
}

TEST_F(DesignRecordTest, AMissingRecordIsRefusedWithItsPath) {
    try {
        readDesignRecord(folder_);
        FAIL() << "no error for a missing record";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find((folder_ / "designs.json").string()), std::string::npos) << e.what();
    }
}

// Rewrites `record` (designs.json, design_run.json) with `from` replaced by `to` and expects the read
// to fail naming that file and `expected`.
void expectRefused(const fs::path& folder, const std::string& from, const std::string& to, const std::string& expected,
                   const char* record = "designs.json") {
    const fs::path file = folder / record;
    std::ifstream in(file);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    in.close();
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    std::ofstream(file) << text;
    try {
        readDesignRecord(folder);
        FAIL() << "no error after replacing " << from << " by " << to;
    } catch (const std::invalid_argument& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find(file.string()), std::string::npos) << message;
        EXPECT_NE(message.find(expected), std::string::npos) << message;
    }
}

TEST_F(DesignRecordTest, AMalformedRecordIsRefusedNamingTheFault) {
    const RobustDesigns designs = sampleDesigns();
    writeDesignRecord(designs, folder_);
    expectRefused(folder_, "\"with_force_terms\"", "\"sideways\"", "unknown value \"sideways\"");
    writeDesignRecord(designs, folder_);
    expectRefused(folder_, "\"format_version\": 2", "\"format_version\": 3", "format_version 3");
    writeDesignRecord(designs, folder_);
    expectRefused(folder_, "\"mu_upper\": \"inf\"", "\"mu_upper\": \"infinite\"", "not a number: \"infinite\"");
    writeDesignRecord(designs, folder_);
    expectRefused(folder_, "\"stop_reason\"", "\"stop_cause\"", "stop_reason");
    writeDesignRecord(designs, folder_);
    expectRefused(folder_, "\"blas\"", "\"basic\"", "blas");
    writeDesignRecord(designs, folder_);
    expectRefused(folder_, "\"mu_mixed\": {", "\"mu_mix\": {", "mu_mixed", "design_run.json");
    writeDesignRecord(designs, folder_);
    expectRefused(folder_, "\"step_seconds\": [\n        3.5,", "\"step_seconds\": [", "1 step times for 2 steps",
                  "design_run.json");
}

TEST_F(DesignRecordTest, ARecordWithoutTheHinfControllerIsRefused) {
    RobustDesigns designs = sampleDesigns();
    designs.controllers.erase(designs.controllers.begin());
    writeDesignRecord(designs, folder_);
    EXPECT_THROW(readDesignRecord(folder_), std::invalid_argument);
}

}  // namespace
}  // namespace avcosim::robust_problem
