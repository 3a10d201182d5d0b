#include "master/importer/fmu.hpp"
#include "master/importer/instance.hpp"
#include "core/lti/state_space_json.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace avcosim {
namespace {

namespace fs = std::filesystem;
using importer::FmiCallError;
using importer::Fmu;
using importer::Instance;

const std::shared_ptr<Fmu>& fmu() {
    static const std::shared_ptr<Fmu> loaded = Fmu::load(LTI_CONTROLLER_FMU);
    return loaded;
}

unsigned vr(const char* name) { return fmu()->description().at(name).valueReference; }

fs::path writeText(const std::string& name, const std::string& text) {
    const fs::path path = fs::path(testing::TempDir()) / ("lti_controller_" + name + ".json");
    std::ofstream(path) << text;
    return path;
}

fs::path writeSystem(const std::string& name, const lti::StateSpace& sys) {
    const fs::path path = fs::path(testing::TempDir()) / ("lti_controller_" + name + ".json");
    lti::writeStateSpaceJson(sys, path);
    return path;
}

// x' = -a x + b y1, u1 = c x: a step of y1 gives u1(t) = c b / a (1 - e^(-a t)).
constexpr double a = 3.0, b = 2.0, c = 0.5;
lti::StateSpace firstOrder(double sampleTime = 0.0) {
    lti::StateSpace sys;
    sys.A = Eigen::MatrixXd::Constant(1, 1, sampleTime > 0 ? 0.5 : -a);
    sys.B = Eigen::MatrixXd::Constant(1, 1, sampleTime > 0 ? 1.0 : b);
    sys.C = Eigen::MatrixXd::Constant(1, 1, sampleTime > 0 ? 1.0 : c);
    sys.D = Eigen::MatrixXd::Zero(1, 1);
    sys.inputs = {"e"};
    sys.outputs = {"u"};
    sys.sampleTime = sampleTime;
    return sys;
}

// An initialised instance running the controller in `file` (empty: the default parameters).
Instance start(const fs::path& file, double enableTime = 0.0) {
    Instance instance(fmu(), "controller");
    if (!file.empty()) {
        const std::string path = file.string();
        instance.setString(std::array{vr("controllerFile")}, std::span(&path, 1));
    }
    instance.setReal(std::array{vr("enableTime")}, std::array{enableTime});
    instance.setupExperiment(0.0);
    instance.enterInitializationMode();
    instance.exitInitializationMode();
    return instance;
}

double get(Instance& instance, const char* name) {
    double value = 0.0;
    instance.getReal(std::array{vr(name)}, std::span(&value, 1));
    return value;
}
void set(Instance& instance, const char* name, double value) {
    instance.setReal(std::array{vr(name)}, std::array{value});
}

TEST(LtiController, DefaultParametersRunTheShippedExampleGain) {
    Instance instance = start({});
    set(instance, "y1", 2.0);
    EXPECT_EQ(get(instance, "u1"), -2.0);
    EXPECT_EQ(get(instance, "u2"), 0.0);
    instance.doStep(0.0, 1e-3);
    EXPECT_EQ(get(instance, "u1"), -2.0);
    int order = -1;
    instance.getInteger(std::array{vr("nStates")}, std::span(&order, 1));
    EXPECT_EQ(order, 0);
}

TEST(LtiController, ContinuousFirstOrderStepResponseIsExactAtCommunicationPoints) {
    Instance instance = start(writeSystem("first_order", firstOrder()));
    int order = -1;
    instance.getInteger(std::array{vr("nStates")}, std::span(&order, 1));
    EXPECT_EQ(order, 1);
    set(instance, "y1", 1.0);
    double t = 0.0;
    // The step size changes midway: the exact map is recomputed.
    for (const double h : {0.01, 0.025}) {
        for (int k = 0; k < 40; ++k) {
            instance.doStep(t, h);
            t += h;
            const double expected = c * b / a * (1.0 - std::exp(-a * t));
            ASSERT_NEAR(get(instance, "u1"), expected, 1e-13) << "t = " << t << ", h = " << h;
        }
    }
}

// Instances share what they read and discretise; a file rewritten in place, at once and with
// the same size, is still read again.
TEST(LtiController, ARewrittenControllerFileIsReadAgain) {
    lti::StateSpace gain;
    gain.D = Eigen::MatrixXd::Constant(1, 1, 2.0);
    gain.A.resize(0, 0);
    gain.B.resize(0, 1);
    gain.C.resize(1, 0);
    const auto file = writeSystem("rewritten", gain);
    for (const double k : {2.0, 3.0, 2.0}) {
        gain.D(0, 0) = k;
        lti::writeStateSpaceJson(gain, file);
        Instance instance = start(file);
        set(instance, "y1", 1.0);
        instance.doStep(0.0, 1e-3);
        EXPECT_EQ(get(instance, "u1"), k);
    }
}

TEST(LtiController, DiscreteDesignRunsWholeSamplesPerStep) {
    // x[k+1] = 0.5 x[k] + y, u = x: a unit step gives u[k] = 2 (1 - 0.5^k).
    const double Ts = 0.01;
    const auto file = writeSystem("discrete", firstOrder(Ts));
    for (const int samples : {1, 3}) {
        Instance instance = start(file);
        set(instance, "y1", 1.0);
        const double h = samples * Ts;
        for (int j = 1; j <= 10; ++j) {
            instance.doStep((j - 1) * h, h);
            ASSERT_NEAR(get(instance, "u1"), 2.0 * (1.0 - std::pow(0.5, samples * j)), 1e-14)
                << samples << " samples per step, step " << j;
        }
    }
    Instance fractional = start(file);
    try {
        fractional.doStep(0.0, 1.5 * Ts);
        FAIL() << "a step of 1.5 samples was accepted";
    } catch (const FmiCallError& e) {
        EXPECT_NE(std::string(e.what()).find("not a whole number"), std::string::npos) << e.what();
    }
}

TEST(LtiController, RestsAtZeroBeforeTheEnableTime) {
    const double enableTime = 0.05, h = 0.01;
    Instance instance = start(writeSystem("enable", firstOrder()), enableTime);
    set(instance, "y1", 1.0);
    for (int k = 1; k <= 20; ++k) {
        instance.doStep((k - 1) * h, h);
        const double t = k * h;
        const double expected = t < enableTime ? 0.0 : c * b / a * (1.0 - std::exp(-a * (t - enableTime)));
        ASSERT_NEAR(get(instance, "u1"), expected, 1e-13) << "t = " << t;
    }
}

TEST(LtiController, DirectFeedthroughAppearsAtTheSameCommunicationPoint) {
    lti::StateSpace gain;
    gain.A.resize(0, 0);
    gain.B.resize(0, 2);
    gain.C.resize(2, 0);
    gain.D.resize(2, 2);
    gain.D << 1.0, 2.0, 3.0, -4.0;
    Instance instance(fmu(), "feedthrough");
    const std::string path = writeSystem("feedthrough", gain).string();
    instance.setString(std::array{vr("controllerFile")}, std::span(&path, 1));
    instance.setupExperiment(0.0);
    instance.enterInitializationMode();
    set(instance, "y1", 0.5);
    set(instance, "y2", -1.5);
    EXPECT_EQ(get(instance, "u1"), 0.5 - 3.0) << "in initialization mode";
    instance.exitInitializationMode();
    instance.doStep(0.0, 0.1);
    set(instance, "y1", 2.0);
    EXPECT_EQ(get(instance, "u1"), 2.0 - 3.0);
    EXPECT_EQ(get(instance, "u2"), 6.0 + 6.0);
}

TEST(LtiController, StateSaveAndRestoreRepeatsTheTrajectory) {
    Instance instance = start(writeSystem("state", firstOrder()));
    set(instance, "y1", 1.0);
    const double h = 0.02;
    for (int k = 0; k < 5; ++k) instance.doStep(k * h, h);
    fmi2FMUstate saved = instance.getState();
    const std::vector<char> bytes = instance.serializeState(saved);
    std::vector<double> first;
    for (int k = 5; k < 10; ++k) {
        instance.doStep(k * h, h);
        first.push_back(get(instance, "u1"));
    }
    for (const bool viaBytes : {false, true}) {
        fmi2FMUstate restored = viaBytes ? instance.deserializeState(bytes) : saved;
        instance.setState(restored);
        for (int k = 5; k < 10; ++k) {
            instance.doStep(k * h, h);
            EXPECT_EQ(get(instance, "u1"), first[static_cast<std::size_t>(k - 5)]) << "viaBytes " << viaBytes;
        }
        if (viaBytes) instance.freeState(restored);
    }
    instance.freeState(saved);
}

struct BadController {
    const char* label;
    const char* json;  // nullptr: point controllerFile at a file that does not exist
    const char* messageFragment;
};

class MalformedController : public testing::TestWithParam<BadController> {};

TEST_P(MalformedController, FailsInitializationNamingTheProblem) {
    const auto& bad = GetParam();
    const fs::path file = bad.json ? writeText(bad.label, bad.json) : fs::path(testing::TempDir()) / "absent.json";
    try {
        start(file);
        FAIL() << "initialised with " << bad.label;
    } catch (const FmiCallError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find(bad.messageFragment), std::string::npos) << message;
        EXPECT_NE(message.find("controllerFile"), std::string::npos) << message;
        EXPECT_NE(message.find("returned fmi2Error"), std::string::npos) << message;
    }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, MalformedController,
    testing::Values(
        BadController{"missing_file", nullptr, "cannot open"},
        BadController{"syntax", R"({"A": [[)", "not valid JSON"},
        BadController{"missing_key", R"({"A": [[-1]], "B": [[1]], "C": [[1]]})", "missing key \"D\""},
        BadController{"ragged", R"({"A": [[-1, 0], [0]], "B": [[1], [1]], "C": [[1, 0]], "D": [[0]]})", "A is ragged"},
        BadController{"dimensions", R"({"A": [[-1]], "B": [[1, 2]], "C": [[1]], "D": [[0]]})",
                      "D is 1x1 but must be 1x2"},
        BadController{"non_numeric", R"({"A": [[-1]], "B": [[1]], "C": [[true]], "D": [[0]]})", "C(0,0) is not a number"},
        BadController{"too_many_inputs", R"({"A": [], "B": [], "C": [], "D": [[1, 1, 1, 1, 1]]})",
                      "has 5 inputs and 1 outputs; at most 4 and 2"},
        BadController{"too_many_outputs", R"({"A": [], "B": [], "C": [], "D": [[1], [1], [1]]})",
                      "has 1 inputs and 3 outputs; at most 4 and 2"}),
    [](const testing::TestParamInfo<BadController>& info) { return std::string(info.param.label); });

TEST(LtiController, EmptyControllerFileIsAnError) {
    Instance instance(fmu(), "empty");
    const std::string empty;
    instance.setString(std::array{vr("controllerFile")}, std::span(&empty, 1));
    instance.setupExperiment(0.0);
    instance.enterInitializationMode();
    try {
        instance.exitInitializationMode();
        FAIL() << "an empty controllerFile was accepted";
    } catch (const FmiCallError& e) {
        EXPECT_NE(std::string(e.what()).find("controllerFile is empty"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace avcosim
