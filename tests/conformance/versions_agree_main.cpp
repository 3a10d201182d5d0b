// fmi_versions_agree <unit.fmu> <fmi3/unit.fmu> [NAME=VALUE...]: the FMI 2.0 and FMI 3.0 builds
// of one unit expose the same variables and, on the same start values and inputs, give the same
// outputs to the last bit over the default experiment.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "tests/conformance/drive.hpp"
#include "tests/conformance/start_arguments.hpp"

namespace avcosim::conformance {
namespace {

struct Pair {
    std::shared_ptr<TestedFmu> fmi2, fmi3;
    Starts starts;
};
Pair& pair() {
    static Pair p;
    return p;
}

const TestedDescription& md2() { return pair().fmi2->description(); }
const TestedDescription& md3() { return pair().fmi3->description(); }

TEST(FmiVersions, ExposeTheSameVariablesWithTheSameReferencesAndStarts) {
    ASSERT_EQ(md2().fmiVersion, 2);
    ASSERT_EQ(md3().fmiVersion, 3);
    EXPECT_EQ(md2().instantiationToken, md3().instantiationToken);
    EXPECT_EQ(md2().modelIdentifier, md3().modelIdentifier);
    EXPECT_EQ(md2().startTime, md3().startTime);
    EXPECT_EQ(md2().stepSize, md3().stepSize);
    EXPECT_EQ(md2().stopTime, md3().stopTime);
    for (const TestedVariable& v : md2().variables) {
        const TestedVariable* w = md3().find(v.name);
        ASSERT_NE(w, nullptr) << v.name << " is missing from the FMI 3.0 description";
        EXPECT_EQ(w->valueReference, v.valueReference) << v.name;
        EXPECT_EQ(w->kind, v.kind) << v.name;
        EXPECT_EQ(w->causality, v.causality) << v.name;
        EXPECT_EQ(w->variability, v.variability) << v.name;
        EXPECT_EQ(w->start, v.start) << v.name;
    }
    // FMI 3.0 adds exactly its required independent variable.
    ASSERT_EQ(md3().variables.size(), md2().variables.size() + 1);
    EXPECT_EQ(md3().variables.back().causality, "independent");
}

// What a run over the default experiment gave: the outputs after each accepted step, and where
// and how it ended (a unit may refuse a step on these synthetic inputs, say an adaptive filter
// whose output grows past its bound: both versions must then refuse the same step the same way).
struct DefaultRun {
    Trajectory outputs;
    int steps = 0;
    Status end = Status::ok;
};

// Steps the default experiment with the same deterministic inputs as every other check.
DefaultRun defaultRun(TestedFmu& fmu, double amplitude) {
    const TestedDescription& md = fmu.description();
    auto instance = fmu.instantiate("agree");
    initialize(*instance, md, pair().starts);
    const double span = md.stopTime.value_or(md.startTime + 1000 * md.stepSize) - md.startTime;
    const int steps = static_cast<int>(std::floor(span / md.stepSize + 1e-9));
    DefaultRun r;
    for (; r.steps < steps; ++r.steps) {
        setInputs(*instance, md, r.steps, amplitude);
        r.end = instance->doStep(md.startTime + r.steps * md.stepSize, md.stepSize);
        if (r.end != Status::ok) break;
        const Trajectory now = outputs(*instance, md);
        r.outputs.insert(r.outputs.end(), now.begin(), now.end());
    }
    return r;
}

TEST(FmiVersions, GiveBitIdenticalOutputsOnTheSameInputs) {
    const DefaultRun a = defaultRun(*pair().fmi2, 1.0);
    const DefaultRun b = defaultRun(*pair().fmi3, 1.0);
    ASSERT_FALSE(a.outputs.empty()) << "the FMI 2.0 build refused its first step";
    EXPECT_EQ(firstDifference(a.outputs, b.outputs), "");
    EXPECT_EQ(a.steps, b.steps) << "the runs end at different steps";
    EXPECT_EQ(a.end, b.end) << "the runs end differently: " << toString(a.end) << " / " << toString(b.end);
    RecordProperty("acceptedSteps", std::to_string(a.steps));
}

}  // namespace
}  // namespace avcosim::conformance

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    if (argc < 3) {
        std::cerr << "usage: " << argv[0] << " <unit.fmu> <fmi3/unit.fmu> [NAME=VALUE...]\n";
        return 2;
    }
    auto& p = avcosim::conformance::pair();
    if (const auto bad = avcosim::conformance::parseStarts(argc, argv, 3, p.starts)) {
        std::cerr << argv[0] << ": start value '" << *bad << "' is not NAME=VALUE\n";
        return 2;
    }
    try {
        p.fmi2 = avcosim::conformance::TestedFmu::load(argv[1]);
        p.fmi3 = avcosim::conformance::TestedFmu::load(argv[2]);
    } catch (const std::exception& e) {
        std::cerr << argv[0] << ": " << e.what() << "\n";
        return 1;
    }
    return RUN_ALL_TESTS();
}
