#include <gtest/gtest.h>

#include "fmi/variable_rules.hpp"

namespace avcosim::fmi {
namespace {

VariableSpec spec(Causality c, Variability v, Initial i = Initial::none) {
    VariableSpec s;
    s.name = "v";
    s.causality = c;
    s.variability = v;
    s.initial = i;
    return s;
}

void check(Type type, const VariableSpec& s) {
    double storage = 0;
    checkCombination(Variable{s, type, 0, &storage});
}

TEST(VariableRules, DefaultInitialPerCombination) {
    EXPECT_EQ(effectiveInitial(spec(Causality::parameter, Variability::fixed)), Initial::exact);
    EXPECT_EQ(effectiveInitial(spec(Causality::calculatedParameter, Variability::fixed)), Initial::calculated);
    EXPECT_EQ(effectiveInitial(spec(Causality::input, Variability::continuous)), Initial::none);
    EXPECT_EQ(effectiveInitial(spec(Causality::output, Variability::continuous)), Initial::calculated);
    EXPECT_EQ(effectiveInitial(spec(Causality::output, Variability::constant)), Initial::exact);
    EXPECT_EQ(effectiveInitial(spec(Causality::output, Variability::discrete, Initial::exact)), Initial::exact);
}

TEST(VariableRules, StartValuesWhereTheStandardWantsThem) {
    EXPECT_TRUE(hasStart(spec(Causality::input, Variability::continuous)));
    EXPECT_TRUE(hasStart(spec(Causality::parameter, Variability::tunable)));
    EXPECT_FALSE(hasStart(spec(Causality::output, Variability::continuous)));
    EXPECT_FALSE(hasStart(spec(Causality::calculatedParameter, Variability::fixed)));
    EXPECT_TRUE(hasStart(spec(Causality::local, Variability::continuous, Initial::approx)));
}

TEST(VariableRules, IllegalCombinationsAreRefusedWithTheName) {
    EXPECT_THROW(check(Type::Real, spec(Causality::parameter, Variability::continuous)), UnitError);
    EXPECT_THROW(check(Type::Real, spec(Causality::input, Variability::constant)), UnitError);
    EXPECT_THROW(check(Type::Real, spec(Causality::input, Variability::fixed)), UnitError);
    EXPECT_THROW(check(Type::Real, spec(Causality::independent, Variability::discrete)), UnitError);
    EXPECT_THROW(check(Type::Real, spec(Causality::parameter, Variability::fixed, Initial::calculated)), UnitError);
    EXPECT_THROW(check(Type::Real, spec(Causality::input, Variability::continuous, Initial::exact)), UnitError);
    EXPECT_THROW(check(Type::Integer, spec(Causality::output, Variability::continuous)), UnitError);
    EXPECT_NO_THROW(check(Type::Real, spec(Causality::output, Variability::continuous)));
    EXPECT_NO_THROW(check(Type::Integer, spec(Causality::parameter, Variability::fixed)));
    try {
        check(Type::Real, spec(Causality::parameter, Variability::discrete));
        FAIL();
    } catch (const UnitError& e) {
        EXPECT_NE(std::string(e.what()).find("'v'"), std::string::npos) << e.what();
    }
}

TEST(VariableRules, WhatMayBeSetInEachState) {
    const auto input = spec(Causality::input, Variability::continuous);
    const auto fixed = spec(Causality::parameter, Variability::fixed);
    const auto tunable = spec(Causality::parameter, Variability::tunable);
    const auto output = spec(Causality::output, Variability::continuous);
    const auto calculated = spec(Causality::calculatedParameter, Variability::fixed);
    EXPECT_TRUE(maySet(fixed, Phase::instantiated));
    EXPECT_TRUE(maySet(fixed, Phase::initializationMode));
    EXPECT_FALSE(maySet(fixed, Phase::stepComplete));
    EXPECT_TRUE(maySet(tunable, Phase::stepComplete));
    EXPECT_TRUE(maySet(input, Phase::stepComplete));
    for (const Phase p : {Phase::instantiated, Phase::initializationMode, Phase::stepComplete}) {
        EXPECT_FALSE(maySet(output, p));
        EXPECT_FALSE(maySet(calculated, p));
    }
    EXPECT_FALSE(maySet(input, Phase::terminated));
}

TEST(VariableRules, RegistrationProblemsAreAllListed) {
    UnitInfo info;
    info.modelName = info.modelIdentifier = info.guid = "X";
    double a = 0, b = 0, c = 0;
    Registry registry;
    registry.real(a, {.name = "a", .causality = Causality::input});
    registry.real(b, {.name = "a", .causality = Causality::output, .unit = "N"});
    VariableSpec dependent;
    dependent.name = "y";
    dependent.causality = Causality::output;
    dependent.dependsOn = {"nothing"};
    registry.real(c, dependent);
    try {
        checkRegistration(info, registry);
        FAIL();
    } catch (const UnitError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("declared twice"), std::string::npos) << what;
        EXPECT_NE(what.find("unit 'N'"), std::string::npos) << what;
        EXPECT_NE(what.find("'nothing'"), std::string::npos) << what;
    }
}

TEST(VariableRules, LogCategoriesStartWithTheStandardOnes) {
    UnitInfo info;
    info.logCategories = {"logAll", "logSolver"};
    const auto all = logCategories(info);
    EXPECT_EQ(all.front(), "logEvents");
    EXPECT_EQ(all.back(), "logSolver");
    EXPECT_EQ(std::count(all.begin(), all.end(), "logAll"), 1);
}

}  // namespace
}  // namespace avcosim::fmi
