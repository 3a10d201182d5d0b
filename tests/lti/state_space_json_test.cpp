#include "core/lti/state_space_json.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

namespace avcosim::lti {
namespace {

namespace fs = std::filesystem;

fs::path scratchFile(const std::string& name) {
    return fs::path(testing::TempDir()) / ("lti_json_" + name + ".json");
}

fs::path writeText(const std::string& name, const std::string& text) {
    const auto path = scratchFile(name);
    std::ofstream(path) << text;
    return path;
}

TEST(StateSpaceJson, RoundTripIsExact) {
    StateSpace sys;
    sys.A.resize(3, 3);
    sys.A << -1.0 / 3.0, std::numbers::pi, 1e-300, -2.5e17, 0.1, -0.0, 7.0, 5e-324, -1.0;
    sys.B.resize(3, 2);
    sys.B << 1.0 / 7.0, 0.0, std::sqrt(2.0), -1e300, 3.0, 4.0;
    sys.C.resize(2, 3);
    sys.C << 0.1, 0.2, 0.3, std::numbers::e, -1e-17, 1.0;
    sys.D.resize(2, 2);
    sys.D << 0.0, 1.0 / 9.0, -2.0, 123456789.123456789;
    sys.inputs = {"am2", "am3"};
    sys.outputs = {"u", "v"};
    sys.sampleTime = 1.0 / 1600.0;
    const auto path = scratchFile("roundtrip");
    writeStateSpaceJson(sys, path);
    const StateSpace back = readStateSpaceJson(path);
    EXPECT_EQ(back.A, sys.A);
    EXPECT_EQ(back.B, sys.B);
    EXPECT_EQ(back.C, sys.C);
    EXPECT_EQ(back.D, sys.D);
    EXPECT_EQ(back.inputs, sys.inputs);
    EXPECT_EQ(back.outputs, sys.outputs);
    EXPECT_EQ(back.sampleTime, sys.sampleTime);
}

TEST(StateSpaceJson, StaticGainWritesEmptyMatricesAndReadsThemBack) {
    Eigen::MatrixXd K(2, 3);
    K << 1, 2, 3, 4, 5, 6;
    const StateSpace gain = staticGain(K, {"a", "b", "c"}, {"x", "y"});
    const auto path = scratchFile("gain");
    writeStateSpaceJson(gain, path);
    const auto document = nlohmann::json::parse(std::ifstream(path));
    EXPECT_TRUE(document.at("A").empty());
    EXPECT_TRUE(document.at("B").empty());
    EXPECT_TRUE(document.at("C").empty());
    const StateSpace back = readStateSpaceJson(path);
    EXPECT_EQ(back.states(), 0);
    EXPECT_EQ(back.B.rows(), 0);
    EXPECT_EQ(back.B.cols(), 3);
    EXPECT_EQ(back.C.rows(), 2);
    EXPECT_EQ(back.D, K);
}

TEST(StateSpaceJson, OptionalKeysDefaultToUnnamedContinuous) {
    const StateSpace sys = readStateSpaceJson(writeText("minimal", R"({"A": [[-1]], "B": [[1]], "C": [[2]], "D": [[0]]})"));
    EXPECT_FALSE(sys.isDiscrete());
    EXPECT_TRUE(sys.inputs.empty());
    EXPECT_EQ(sys.C(0, 0), 2.0);
}

struct Malformed {
    const char* label;
    const char* text;
    const char* messageFragment;
};

class MalformedJson : public testing::TestWithParam<Malformed> {};

TEST_P(MalformedJson, IsRejectedWithAMessageNamingTheProblem) {
    const auto& c = GetParam();
    const auto path = writeText(c.label, c.text);
    try {
        readStateSpaceJson(path);
        FAIL() << "accepted: " << c.text;
    } catch (const std::invalid_argument& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find(c.messageFragment), std::string::npos) << message;
        EXPECT_NE(message.find(path.string()), std::string::npos) << "no file name in: " << message;
    }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, MalformedJson,
    testing::Values(
        Malformed{"missing_B", R"({"A": [[-1]], "C": [[1]], "D": [[0]]})", "missing key \"B\""},
        Malformed{"ragged_A", R"({"A": [[-1, 0], [1]], "B": [[1], [0]], "C": [[1, 0]], "D": [[0]]})", "A is ragged"},
        Malformed{"string_entry", R"({"A": [[-1]], "B": [["x"]], "C": [[1]], "D": [[0]]})", "B(0,0) is not a number"},
        Malformed{"null_entry", R"({"A": [[-1]], "B": [[1]], "C": [[null]], "D": [[0]]})", "C(0,0) is not a number"},
        Malformed{"row_not_array", R"({"A": [-1], "B": [[1]], "C": [[1]], "D": [[0]]})", "A row 0 is not an array"},
        Malformed{"matrix_not_array", R"({"A": 3, "B": [[1]], "C": [[1]], "D": [[0]]})", "\"A\" must be an array"},
        Malformed{"B_rows", R"({"A": [[-1, 0], [0, -2]], "B": [[1], [0], [3]], "C": [[1, 0]], "D": [[0]]})",
                  "B is 3x1 but must be 2x1"},
        Malformed{"A_not_square", R"({"A": [[-1, 0]], "B": [[1]], "C": [[1]], "D": [[0]]})", "A is 1x2 but must be 1x1"},
        Malformed{"D_cols", R"({"A": [[-1]], "B": [[1]], "C": [[1]], "D": [[0, 1]]})", "D is 1x2 but must be 1x1"},
        Malformed{"empty_B", R"({"A": [[-1]], "B": [], "C": [[1]], "D": [[0]]})", "B is [] but must be 1x1"},
        Malformed{"names", R"({"A": [[-1]], "B": [[1]], "C": [[1]], "D": [[0]], "inputs": ["a", "b"]})",
                  "2 input names for 1 inputs"},
        Malformed{"name_type", R"({"A": [[-1]], "B": [[1]], "C": [[1]], "D": [[0]], "outputs": [1]})",
                  "\"outputs\" holds a non-string"},
        Malformed{"sample_time", R"({"A": [[-1]], "B": [[1]], "C": [[1]], "D": [[0]], "sample_time": -0.1})",
                  "\"sample_time\" must be 0"},
        Malformed{"not_object", R"([1, 2])", "must be a JSON object"},
        Malformed{"syntax", R"({"A": [[-1]], )", "not valid JSON"}),
    [](const testing::TestParamInfo<Malformed>& info) { return std::string(info.param.label); });

TEST(StateSpaceJson, OverflowingEntryIsReportedAsNotFinite) {
    // nlohmann reads 1e999 as infinity or rejects it; either way the error must say what is wrong.
    try {
        readStateSpaceJson(writeText("overflow", R"({"A": [], "B": [], "C": [], "D": [[1e999]]})"));
        FAIL();
    } catch (const std::invalid_argument& e) {
        const std::string message = e.what();
        EXPECT_TRUE(message.find("D(0,0) is not finite") != std::string::npos ||
                    message.find("not valid JSON") != std::string::npos)
            << message;
    }
}

TEST(StateSpaceJson, MissingFileIsARuntimeError) {
    EXPECT_THROW(readStateSpaceJson(scratchFile("does_not_exist_here")), std::runtime_error);
}

TEST(StateSpaceJson, WritingNonFiniteEntriesIsRefused) {
    StateSpace sys = staticGain(Eigen::MatrixXd::Constant(1, 1, std::nan("")));
    EXPECT_THROW(writeStateSpaceJson(sys, scratchFile("nan")), std::invalid_argument);
}

}  // namespace
}  // namespace avcosim::lti
