// A unit's canHandleVariableCommunicationStepSize says what it does with a step other than its
// DefaultExperiment's: taken (with finite outputs) when the flag is true, refused when it is false.
#include <cmath>

#include "tests/conformance/conformance_fixture.hpp"

namespace avcosim::conformance {
namespace {

TEST_F(Conformance, CommunicationStepSizeFlagSaysWhatTheUnitDoes) {
    auto instance = make("step-sizes");
    initialize(*instance);
    const double h = stepSize();
    if (md().canHandleVariableCommunicationStepSize) {
        double t = startTime();
        for (const double factor : {1.0, 0.5, 2.0, 2.5, 1.0}) {
            setInputs(*instance, md(), 1, 1.0);
            require(instance->doStep(t, factor * h), "a step of " + std::to_string(factor * h), *instance);
            t += factor * h;
            for (const double value : outputs(*instance, md()))
                EXPECT_TRUE(std::isfinite(value)) << "after a step of " << factor * h;
        }
    } else {
        EXPECT_EQ(instance->doStep(startTime(), 0.5 * h), Status::error) << "a half step was not refused";
        auto fresh = make("step-sizes-default");
        initialize(*fresh);
        EXPECT_NO_THROW(run(*fresh, 0, 3));
    }
}

}  // namespace
}  // namespace avcosim::conformance
