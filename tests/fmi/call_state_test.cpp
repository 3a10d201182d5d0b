#include <gtest/gtest.h>

#include "fmi/call_state.hpp"

namespace avcosim::fmi {
namespace {

using enum Phase;

TEST(CallState, MasksFollowTheCoSimulationTable) {
    EXPECT_TRUE(allowed::setupExperiment.contains(instantiated));
    EXPECT_FALSE(allowed::setupExperiment.contains(initializationMode));
    EXPECT_TRUE(allowed::exitInitializationMode.contains(initializationMode));
    EXPECT_FALSE(allowed::exitInitializationMode.contains(stepComplete));
    EXPECT_TRUE(allowed::doStep.contains(stepComplete));
    EXPECT_FALSE(allowed::doStep.contains(stepFailed));
    EXPECT_FALSE(allowed::getValues.contains(instantiated));  // no get before initialization mode
    EXPECT_TRUE(allowed::getValues.contains(error));          // values may be read for diagnosis
    EXPECT_FALSE(allowed::setValues.contains(terminated));
    EXPECT_TRUE(allowed::terminate.contains(stepFailed));
    EXPECT_FALSE(allowed::terminate.contains(instantiated));
    EXPECT_TRUE(allowed::reset.contains(error));
    EXPECT_FALSE(allowed::reset.contains(fatal));
    EXPECT_TRUE(allowed::freeInstance.contains(fatal));
    EXPECT_FALSE(allowed::cancelStep.contains(stepComplete));
    EXPECT_FALSE(allowed::getStatus.contains(initializationMode));
}

TEST(CallState, AfterFatalOnlyFreeingIsAllowed) {
    for (const PhaseMask mask : {allowed::setDebugLogging, allowed::setupExperiment, allowed::terminate, allowed::reset,
                                 allowed::getValues, allowed::setValues, allowed::fmuState, allowed::doStep,
                                 allowed::getStatus})
        EXPECT_FALSE(mask.contains(fatal));
}

TEST(CallState, Fmi3MasksFollowTheCoSimulationStateMachine) {
    EXPECT_TRUE(allowed3::getValues.contains(instantiated));  // start values before initialization
    EXPECT_TRUE(allowed3::getValues.contains(terminated));
    EXPECT_FALSE(allowed3::setValues.contains(terminated));
    EXPECT_TRUE(allowed3::terminate.contains(stepComplete));
    EXPECT_FALSE(allowed3::terminate.contains(terminated));  // no second fmi3Terminate
    EXPECT_FALSE(allowed3::doStep.contains(terminated));
    EXPECT_FALSE(allowed3::enterInitializationMode.contains(initializationMode));
    for (const PhaseMask mask : {allowed3::anyLiving, allowed3::getValues, allowed3::setValues, allowed3::fmuState,
                                 allowed3::doStep, allowed3::reset})
        EXPECT_FALSE(mask.contains(fatal));
    EXPECT_TRUE(allowed3::freeInstance.contains(fatal));
}

TEST(CallState, PhasesHaveNames) {
    EXPECT_EQ(phaseName(stepComplete), "stepComplete");
    EXPECT_EQ(phaseName(initializationMode), "initializationMode");
    EXPECT_EQ(phaseName(stepComplete, FmiVersion::fmi3), "Step Mode");
    EXPECT_EQ(phaseName(instantiated, FmiVersion::fmi3), "Instantiated");
}

}  // namespace
}  // namespace avcosim::fmi
