#include "core/signal/number_list.hpp"

#include <gtest/gtest.h>

namespace avcosim::signal {
namespace {

TEST(NumberList, ParsesCommaSeparatedNumbers) {
    EXPECT_EQ(parseNumberList(" 1, 2.5 ,-3e-2,4", "x"), (std::vector<double>{1.0, 2.5, -0.03, 4.0}));
    EXPECT_EQ(parseNumberList("7", "x"), (std::vector<double>{7.0}));
    EXPECT_TRUE(parseNumberList("  ", "x").empty());
}

TEST(NumberList, RejectsEmptyItemsGarbageAndNonFinite) {
    EXPECT_THROW(parseNumberList("1,,2", "x"), std::invalid_argument);
    EXPECT_THROW(parseNumberList("1,2,", "x"), std::invalid_argument);
    EXPECT_THROW(parseNumberList("1;2", "x"), std::invalid_argument);
    EXPECT_THROW(parseNumberList("1, 2Hz", "x"), std::invalid_argument);
    EXPECT_THROW(parseNumberList("nan", "x"), std::invalid_argument);
    EXPECT_THROW(parseNumberList("1e999", "x"), std::invalid_argument);
}

TEST(NumberList, MessageNamesTheListAndTheItem) {
    try {
        parseNumberList("1, two", "frequencies");
        FAIL() << "no exception";
    } catch (const std::invalid_argument& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("frequencies"), std::string::npos) << message;
        EXPECT_NE(message.find("two"), std::string::npos) << message;
    }
}

}  // namespace
}  // namespace avcosim::signal
