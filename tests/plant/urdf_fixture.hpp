// Writes URDF variants of the shipped structures into a temporary folder for error tests.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace avcosim::plant::test {

inline std::filesystem::path shippedStructure(const std::string& name) {
    return std::filesystem::path(AVCOSIM_PLANT_RESOURCE_DIR) / (name + ".urdf");
}

inline std::string readFile(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// The robust-study file with one piece of text replaced (the piece must be there).
class UrdfVariants : public ::testing::Test {
protected:
    std::filesystem::path variant(const std::string& from, const std::string& to) {
        auto text = readFile(shippedStructure("robust_study"));
        const auto at = text.find(from);
        EXPECT_NE(at, std::string::npos) << "fixture text not found: " << from;
        if (at != std::string::npos) text.replace(at, from.size(), to);
        return write(text);
    }
    std::filesystem::path write(const std::string& text) {
        const auto dir = std::filesystem::temp_directory_path() /
                         ("avcosim_plant_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        std::filesystem::create_directories(dir);
        const auto p = dir / ("variant" + std::to_string(count_++) + ".urdf");
        std::ofstream(p) << text;
        return p;
    }

private:
    int count_ = 0;
};

}  // namespace avcosim::plant::test
