// The importer on the packed ConformanceProbe (y = gain*u + x, dx/dt = rate*u, gain 2, rate 1).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <zip.h>

#include "master/importer/fmu.hpp"
#include "master/importer/instance.hpp"

namespace avcosim::importer {
namespace {

std::shared_ptr<Fmu> probe() { return Fmu::load(AVCOSIM_PROBE_FMU); }

TEST(Importer, ParsesTheDescription) {
    const auto fmu = probe();
    const ModelDescription& md = fmu->description();
    EXPECT_EQ(md.fmiVersion, "2.0");
    EXPECT_EQ(md.modelIdentifier, "ConformanceProbe");
    EXPECT_EQ(md.guid, "{5b0d6c1e-8f3a-4d27-9a61-c0ffee000001}");
    EXPECT_TRUE(md.canGetAndSetFMUstate);
    EXPECT_EQ(md.stepSize, 0.01);
    EXPECT_EQ(md.variables.size(), 13u);
    const ModelVariable& gain = md.at("gain");
    EXPECT_EQ(gain.type, VarType::Real);
    EXPECT_EQ(gain.initial, "exact");  // the standard's default for a fixed parameter
    EXPECT_EQ(gain.start, "2");
    EXPECT_EQ(md.at("u").unit, "m/s");
    EXPECT_EQ(md.at("y").initial, "calculated");
    EXPECT_EQ(md.find("nothing"), nullptr);
    EXPECT_THROW(md.at("nothing"), ImportError);
    EXPECT_EQ(md.logCategories.back(), "logProbe");
    EXPECT_TRUE(fmu->resourceUri().starts_with("file:///"));
    EXPECT_TRUE(fmu->resourceUri().ends_with("/resources/"));
}

TEST(Importer, RunsTheProbeWithFeedthroughAndIntegration) {
    Instance instance(probe(), "probe");
    instance.setupExperiment(0.0, 1.0);
    instance.setStart("gain", "3");
    instance.enterInitializationMode();
    instance.exitInitializationMode();
    const auto& md = instance.fmu()->description();
    const unsigned u[] = {md.at("u").valueReference};
    const unsigned yx[] = {md.at("y").valueReference, md.at("x").valueReference};
    const double one[] = {1.0};
    double out[2];
    for (int k = 0; k < 10; ++k) {
        instance.setReal(u, one);
        instance.doStep(k * 0.01, 0.01);
    }
    instance.getReal(yx, out);
    EXPECT_NEAR(out[1], 0.1, 1e-12);
    EXPECT_NEAR(out[0], 3.0 + 0.1, 1e-12);
    const double two[] = {2.0};
    instance.setReal(u, two);  // feedthrough: visible before the next step
    instance.getReal(yx, out);
    EXPECT_NEAR(out[0], 6.0 + 0.1, 1e-12);
    std::string greeting[1];
    const unsigned g[] = {md.at("greeting").valueReference};
    instance.getString(g, greeting);
    EXPECT_EQ(greeting[0], "hello from the probe");
    EXPECT_NEAR(instance.time(), 0.1, 1e-15);
}

TEST(Importer, FailedCallsNameInstanceFunctionTimeAndMessages) {
    Instance instance(probe(), "failing");
    instance.setupExperiment(0.0);
    instance.enterInitializationMode();
    instance.exitInitializationMode();
    try {
        instance.doStep(0.5, 0.01);  // the instance is at t = 0
        FAIL() << "doStep at the wrong time was accepted";
    } catch (const FmiCallError& e) {
        const std::string what = e.what();
        EXPECT_EQ(e.status, fmi2Error);
        EXPECT_NE(what.find("'failing'"), std::string::npos) << what;
        EXPECT_NE(what.find("fmi2DoStep"), std::string::npos) << what;
        EXPECT_NE(what.find("t=0.000000"), std::string::npos) << what;
        EXPECT_NE(what.find("does not continue"), std::string::npos) << what;
    }
    EXPECT_FALSE(instance.messages().empty());
}

TEST(Importer, SetStartParsesByTypeAndRejectsBadText) {
    Instance instance(probe(), "starts");
    EXPECT_NO_THROW(instance.setStart("stepOffset", "7"));
    EXPECT_NO_THROW(instance.setStart("enabled", "false"));
    EXPECT_NO_THROW(instance.setStart("greetingFile", "greeting.txt"));
    EXPECT_THROW(instance.setStart("gain", "two"), ImportError);
    EXPECT_THROW(instance.setStart("stepOffset", "1.5"), ImportError);
    EXPECT_THROW(instance.setStart("enabled", "yes"), ImportError);
    EXPECT_THROW(instance.setStart("noSuchVariable", "1"), ImportError);
    EXPECT_THROW(instance.setStart("y", "1"), FmiCallError);  // a calculated output
}

TEST(Importer, MovedInstanceKeepsWorking) {
    Instance first(probe(), "moved");
    Instance second = std::move(first);
    EXPECT_EQ(first.component(), nullptr);
    second.setupExperiment(0.0);
    second.enterInitializationMode();
    second.exitInitializationMode();
    EXPECT_NO_THROW(second.doStep(0.0, 0.01));
}

TEST(Importer, TemporaryDirectoryIsRemovedWithTheLastReference) {
    std::filesystem::path directory;
    {
        auto fmu = probe();
        directory = fmu->directory();
        EXPECT_TRUE(std::filesystem::exists(directory / "modelDescription.xml"));
        Instance instance(fmu, "holder");
        fmu.reset();
        EXPECT_TRUE(std::filesystem::exists(directory));  // the instance still holds it
    }
    EXPECT_FALSE(std::filesystem::exists(directory));
}

std::filesystem::path zipWith(const std::string& entry, const std::string& name) {
    const auto file = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove(file);
    int error = 0;
    zip_t* z = zip_open(file.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &error);
    static const char text[] = "x";
    zip_source_t* source = zip_source_buffer(z, text, 1, 0);
    zip_file_add(z, entry.c_str(), source, ZIP_FL_OVERWRITE);
    zip_close(z);
    return file;
}

TEST(Importer, RejectsUnsafeOrBrokenArchives) {
    EXPECT_THROW(Fmu::load(zipWith("../escape.txt", "avcosim-escape.fmu")), ImportError);
    EXPECT_THROW(Fmu::load(zipWith("a/../../escape.txt", "avcosim-escape2.fmu")), ImportError);
    EXPECT_THROW(Fmu::load(zipWith("resources/x.txt", "avcosim-nodescription.fmu")), ImportError);
    EXPECT_THROW(Fmu::load("/nonexistent/unit.fmu"), ImportError);
    const auto notZip = std::filesystem::temp_directory_path() / "avcosim-notzip.fmu";
    std::ofstream(notZip) << "not a zip";
    EXPECT_THROW(Fmu::load(notZip), ImportError);
    EXPECT_FALSE(std::filesystem::exists(std::filesystem::temp_directory_path() / "escape.txt"));
}

TEST(Importer, FileUriEncodesSpecialCharacters) {
    EXPECT_EQ(fileUri("/tmp/a b/r%s"), "file:///tmp/a%20b/r%25s/");
}

}  // namespace
}  // namespace avcosim::importer
