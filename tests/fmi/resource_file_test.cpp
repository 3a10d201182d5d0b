// Context::resourceFile: the one rule every unit uses to find the file a parameter names.
#include <gtest/gtest.h>

#include "fmi/unit.hpp"

namespace avcosim::fmi {
namespace {

class FixedContext final : public Context {
public:
    explicit FixedContext(std::string resources) : resources_(std::move(resources)) {}
    const std::string& resourceDirectory() const override { return resources_; }
    const std::string& instanceName() const override { return name_; }
    void log(const char*, const std::string&) const override {}

private:
    std::string resources_;
    std::string name_ = "test";
};

TEST(ResourceFile, RelativeNamesAreInTheResourceFolder) {
    const FixedContext context("/fmu/resources");
    EXPECT_EQ(context.resourceFile("gain.json"), "/fmu/resources/gain.json");
    EXPECT_EQ(context.resourceFile("paths/secondary.txt"), "/fmu/resources/paths/secondary.txt");
}

TEST(ResourceFile, AbsolutePathsAndFileUrisAreTakenAsTheyAre) {
    const FixedContext context("/fmu/resources");
    EXPECT_EQ(context.resourceFile("/data/plant.urdf"), "/data/plant.urdf");
    EXPECT_EQ(context.resourceFile("file:///data/my%20plant.urdf"), "/data/my plant.urdf");
    EXPECT_EQ(context.resourceFile("file:/data/plant.urdf"), "/data/plant.urdf");
}

TEST(ResourceFile, WhatCannotBeResolvedIsAUnitErrorNamingIt) {
    const FixedContext context("/fmu/resources");
    EXPECT_THROW(context.resourceFile(""), UnitError);
    try {
        context.resourceFile("file://elsewhere/data.txt");
        FAIL() << "a remote file URI was accepted";
    } catch (const UnitError& e) {
        EXPECT_NE(std::string(e.what()).find("file://elsewhere/data.txt"), std::string::npos) << e.what();
    }
    const FixedContext noResources("");
    EXPECT_EQ(noResources.resourceFile("/abs/file.json"), "/abs/file.json");
    try {
        noResources.resourceFile("gain.json");
        FAIL() << "a relative name resolved without a resource folder";
    } catch (const UnitError& e) {
        EXPECT_NE(std::string(e.what()).find("'gain.json'"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace avcosim::fmi
