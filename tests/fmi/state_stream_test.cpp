#include <gtest/gtest.h>

#include "fmi/unit.hpp"

namespace avcosim::fmi {
namespace {

TEST(StateStream, ReadsBackWhatWasWritten) {
    StateWriter out;
    out.value(42);
    out.doubles({1.5, -2.25, 1e300});
    out.text("state");
    StateReader in(out.buffer.data(), out.buffer.size());
    int i = 0;
    std::vector<double> d;
    std::string s;
    in.value(i);
    in.doubles(d);
    in.text(s);
    EXPECT_EQ(i, 42);
    EXPECT_EQ(d, (std::vector<double>{1.5, -2.25, 1e300}));
    EXPECT_EQ(s, "state");
    EXPECT_TRUE(in.atEnd());
}

TEST(StateStream, UnderflowAndAbsurdLengthsThrow) {
    StateWriter out;
    out.value(std::uint64_t{1} << 60);  // a length far beyond the buffer
    StateReader lengths(out.buffer.data(), out.buffer.size());
    std::vector<double> d;
    EXPECT_THROW(lengths.doubles(d), UnitError);
    StateReader shortRead(out.buffer.data(), 4);
    double x = 0;
    EXPECT_THROW(shortRead.value(x), UnitError);
}

}  // namespace
}  // namespace avcosim::fmi
