#include <gtest/gtest.h>

#include <stdexcept>

#include "fmi/resource_uri.hpp"

namespace avcosim::fmi {
namespace {

TEST(ResourceUri, AcceptsTheFormsImportersSend) {
    EXPECT_EQ(pathFromFileUri("file:///tmp/fmu/resources/"), "/tmp/fmu/resources");
    EXPECT_EQ(pathFromFileUri("file:///tmp/fmu/resources"), "/tmp/fmu/resources");
    EXPECT_EQ(pathFromFileUri("file:/tmp/fmu/resources/"), "/tmp/fmu/resources");
    EXPECT_EQ(pathFromFileUri("file://localhost/tmp/fmu/resources"), "/tmp/fmu/resources");
    EXPECT_EQ(pathFromFileUri("file:///"), "/");
}

TEST(ResourceUri, DecodesPercentEscapes) {
    EXPECT_EQ(pathFromFileUri("file:///tmp/my%20fmu/r%C3%A9s/"), "/tmp/my fmu/r\xC3\xA9s");
    EXPECT_EQ(pathFromFileUri("file:///a%2fb"), "/a/b");
}

TEST(ResourceUri, RejectsWhatIsNotALocalAbsolutePath) {
    for (const char* bad : {"http://host/x", "/tmp/plain/path", "file://otherhost/tmp", "file:relative/dir",
                            "file:///bad%2", "file:///bad%zz", "file:///nul%00here", "file://"})
        EXPECT_THROW(pathFromFileUri(bad), std::invalid_argument) << bad;
}

}  // namespace
}  // namespace avcosim::fmi
