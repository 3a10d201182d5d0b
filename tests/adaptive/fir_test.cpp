// Delay line, FIR filter, path contribution and FIR files.
#include "core/adaptive/fir_file.hpp"
#include "core/adaptive/fir_filter.hpp"
#include "core/adaptive/path_contribution.hpp"
#include "core/adaptive/tapped_delay_line.hpp"
#include "tests/adaptive/known_systems.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace avcosim::adaptive;
namespace fs = std::filesystem;

TEST(TappedDelayLine, WindowIsNewestFirstAcrossManyWrapArounds) {
    TappedDelayLine line(3);
    for (int n = 1; n <= 10; ++n) line.push(n);
    const auto w = line.window();
    ASSERT_EQ(w.size(), 3u);
    EXPECT_EQ(w[0], 10);
    EXPECT_EQ(w[1], 9);
    EXPECT_EQ(w[2], 8);
}

TEST(TappedDelayLine, StartsAtZeroAndRestoresExactly) {
    TappedDelayLine line(4);
    for (double v : line.window()) EXPECT_EQ(v, 0.0);
    for (int n = 0; n < 6; ++n) line.push(n * 0.5);
    TappedDelayLine copy(4);
    copy.restore(line.storage(), line.head());
    EXPECT_TRUE(std::equal(line.window().begin(), line.window().end(), copy.window().begin()));
    EXPECT_THROW(TappedDelayLine(5).restore(line.storage(), line.head()), std::invalid_argument);
    EXPECT_THROW(TappedDelayLine(0), std::invalid_argument);
}

TEST(FirFilter, MatchesPlainConvolution) {
    const auto h = known::decayingResponse(37, 3, 1);
    const auto x = known::whiteNoise(500, 2);
    const auto expected = known::convolve(h, x);
    FirFilter fir(h);
    for (std::size_t n = 0; n < x.size(); ++n) EXPECT_NEAR(fir.filter(x[n]), expected[n], 1e-12);
}

TEST(FirFilter, RefusesEmptyOrNonFiniteTaps) {
    EXPECT_THROW(FirFilter({}), std::invalid_argument);
    EXPECT_THROW(FirFilter({1.0, std::nan("")}), std::invalid_argument);
}

TEST(PathContribution, PredictsThePathOutputFromPastControlsOnly) {
    const auto h = known::decayingResponse(20, 1, 3);
    const auto u = known::whiteNoise(200, 4);
    PathContribution contribution(h, "test path");
    known::ControlPath path(h);
    for (double control : u) {
        EXPECT_NEAR(contribution.predicted(), path.output(), 1e-12);
        contribution.record(control);
        path.send(control);
    }
}

class FirFileTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("avcosim_fir_test_" + std::to_string(::getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path file(const char* name, const char* content = nullptr) const {
        const fs::path path = dir_ / name;
        if (content) std::ofstream(path) << content;
        return path;
    }
    fs::path dir_;
};

TEST_F(FirFileTest, JsonAndTextRoundTripBitForBit) {
    const FirModel model{known::decayingResponse(50, 2, 5), 1600.0};
    for (const char* name : {"h.json", "h.txt"}) {
        writeFirFile(file(name), model);
        const FirModel back = readFirFile(file(name));
        EXPECT_EQ(back.taps, model.taps) << name;
        EXPECT_EQ(back.sampleRate, 1600.0) << name;
    }
}

TEST_F(FirFileTest, TextSkipsCommentsAndBlankLinesAndRateIsOptional) {
    const FirModel m = readFirFile(file("h.txt", "# a path\n\n 0.5 \n-2e-3\n# note\n1\n"));
    EXPECT_EQ(m.taps, (std::vector<double>{0.5, -2e-3, 1.0}));
    EXPECT_EQ(m.sampleRate, 0.0);
    EXPECT_NO_THROW(requireSampleRate(m, 1600.0, "h.txt"));
}

TEST_F(FirFileTest, MalformedFilesAreRefusedWithWhereAndWhy) {
    auto messageOf = [](const fs::path& path) {
        try {
            readFirFile(path);
        } catch (const FirFileError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(messageOf(file("bad.txt", "0.1\n0.2 0.3\n")).find("line 2"), std::string::npos);
    EXPECT_NE(messageOf(file("nan.txt", "0.1\nnan\n")).find("line 2"), std::string::npos);
    EXPECT_NE(messageOf(file("empty.txt", "# nothing\n")).find("no coefficients"), std::string::npos);
    EXPECT_NE(messageOf(file("missing.txt")).find("cannot be opened"), std::string::npos);
    EXPECT_NE(messageOf(file("notjson.json", "{\"taps\": [1, 2")).find("not valid JSON"), std::string::npos);
    EXPECT_NE(messageOf(file("notaps.json", "{\"coefficients\": [1]}")).find("\"taps\""), std::string::npos);
    EXPECT_NE(messageOf(file("string.json", "{\"taps\": [1, \"x\"]}")).find("taps[1]"), std::string::npos);
    EXPECT_NE(messageOf(file("rate.json", "{\"taps\": [1], \"sample_rate\": -5}")).find("sample rate"),
              std::string::npos);
    const FirModel at800 = readFirFile(file("r.json", "{\"taps\": [1], \"sample_rate\": 800}"));
    EXPECT_THROW(requireSampleRate(at800, 1600.0, "r.json"), FirFileError);
    EXPECT_THROW(writeFirFile(file("w.txt"), FirModel{{1.0, INFINITY}, 1600}), FirFileError);
}
