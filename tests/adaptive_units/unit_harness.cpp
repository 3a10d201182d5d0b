#include "tests/adaptive_units/unit_harness.hpp"

#include "core/adaptive/fir_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

namespace avcosim::adaptive_units_test {

const std::shared_ptr<importer::Fmu>& packedUnit(const std::string& modelIdentifier) {
    static std::map<std::string, std::shared_ptr<importer::Fmu>> loaded;
    auto& fmu = loaded[modelIdentifier];
    if (!fmu) fmu = importer::Fmu::load(std::filesystem::path(AVCOSIM_FMU_DIR) / (modelIdentifier + ".fmu"));
    return fmu;
}

std::filesystem::path writeFir(const std::string& name, const std::vector<double>& taps) {
    const auto path = std::filesystem::path(testing::TempDir()) / ("adaptive_units_" + name + ".json");
    adaptive::writeFirFile(path, {taps, 1600.0});
    return path;
}

importer::Instance instantiate(const std::string& modelIdentifier,
                               const std::vector<std::pair<std::string, std::string>>& startValues) {
    importer::Instance instance(packedUnit(modelIdentifier), "unit");
    for (const auto& [name, value] : startValues) instance.setStart(name, value);
    instance.setupExperiment(0.0);
    instance.enterInitializationMode();
    return instance;
}

double getReal(importer::Instance& instance, const std::string& name) {
    double value = 0.0;
    const unsigned vr = instance.fmu()->description().at(name).valueReference;
    instance.getReal(std::span(&vr, 1), std::span(&value, 1));
    return value;
}

void setReal(importer::Instance& instance, const std::string& name, double value) {
    const unsigned vr = instance.fmu()->description().at(name).valueReference;
    instance.setReal(std::span(&vr, 1), std::span(&value, 1));
}

std::vector<double> ringingPath() {
    std::vector<double> h(40, 0.0);
    for (std::size_t k = 2; k < h.size(); ++k)
        h[k] = 0.8 * std::pow(0.9, double(k - 2)) * std::cos(0.5 * double(k - 2));
    return h;
}

double twoSines(double t) {
    return std::sin(2 * std::numbers::pi * 40 * t) + 0.5 * std::sin(2 * std::numbers::pi * 110 * t + 1.0);
}

}  // namespace avcosim::adaptive_units_test
