// Drives a unit instance directly (no FMI layer): variables by name through its registration,
// a Context that serves the shipped resources and keeps the log.
#pragma once

#include "fmu_plant/disturbance_source/disturbance_source.hpp"
#include "fmu_plant/three_cart_plant/three_cart_plant.hpp"

#include <gtest/gtest.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace avcosim::plant::test {

class TestContext final : public fmi::Context {
public:
    const std::string& resourceDirectory() const override { return resources_; }
    const std::string& instanceName() const override { return name_; }
    void log(const char* category, const std::string& message) const override {
        messages.push_back(std::string(category) + ": " + message);
    }
    std::optional<double> tolerance() const override { return setupTolerance; }
    mutable std::vector<std::string> messages;
    std::optional<double> setupTolerance;  // as fmi2SetupExperiment would define it

private:
    std::string resources_ = AVCOSIM_PLANT_RESOURCE_DIR;
    std::string name_ = "plant";
};

template <class UnitType>
class UnitUnderTest {
public:
    UnitUnderTest() {
        unit.declare(registry);
        for (const auto& v : registry.variables()) byName[v.spec.name] = &v;
    }
    double& real(const std::string& name) { return *static_cast<double*>(find(name, fmi::Type::Real).storage); }
    int& integer(const std::string& name) { return *static_cast<int*>(find(name, fmi::Type::Integer).storage); }
    bool& boolean(const std::string& name) { return *static_cast<bool*>(find(name, fmi::Type::Boolean).storage); }
    std::string& string(const std::string& name) { return *static_cast<std::string*>(find(name, fmi::Type::String).storage); }

    void initialize(double startTime = 0.0) { unit.initialize(context, startTime); }
    UnitType unit;
    fmi::Registry registry;
    TestContext context;

private:
    const fmi::Variable& find(const std::string& name, fmi::Type type) {
        const auto it = byName.find(name);
        if (it == byName.end() || it->second->type != type) throw std::out_of_range("no such variable: " + name);
        return *it->second;
    }
    std::map<std::string, const fmi::Variable*> byName;
};

class PlantUnderTest : public UnitUnderTest<ThreeCartPlant> {
public:
    // One communication step with inputs u, d held from t on; outputs at t + h afterwards.
    void step(double t, double h, double u, double d) {
        real("u") = u;
        real("d") = d;
        unit.computeOutputs();
        unit.doStep(t, h);
    }
};

using SourceUnderTest = UnitUnderTest<DisturbanceSource>;

}  // namespace avcosim::plant::test
