// The path estimates the adaptive controller units ship: every file parameter's default names a
// file in its FMU's resources/, and each file is the adaptive-study plant's path (the plant unit's
// packed adaptive_study.urdf, sampled exactly) identified as well as NLMS can with its settings.
#include "tests/adaptive_units/unit_harness.hpp"

#include "core/adaptive/fir_file.hpp"
#include "core/adaptive/misalignment.hpp"
#include "core/adaptive/study_sample_rate.hpp"
#include "fmu_controllers/adaptive_common/sampled_path_identification.hpp"
#include "fmu_controllers/adaptive_common/shipped_path_estimates.hpp"
#include "core/lti/held_pulse_response.hpp"
#include "core/lti/interconnect.hpp"
#include "core/plant/linear_models.hpp"
#include "core/plant/structure_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

namespace avcosim::adaptive_units_test {
namespace {

TEST(ShippedPathEstimates, EveryFileParameterDefaultIsShipped) {
    int checked = 0;
    for (const char* unit : {"FxlmsController", "FeedbackFxlmsController", "RlsFeedforwardController"}) {
        const auto& fmu = packedUnit(unit);
        for (const auto& v : fmu->description().variables) {
            if (v.name.size() < 8 || v.name.compare(v.name.size() - 8, 8, "PathFile") != 0 || !v.start || v.start->empty())
                continue;
            const auto file = fmu->resourceDirectory() / *v.start;
            ASSERT_TRUE(std::filesystem::exists(file)) << unit << "." << v.name << " = " << *v.start;
            EXPECT_EQ(adaptive::readFirFile(file).sampleRate, adaptive::studySampleRate) << file;
            EXPECT_NE(v.description.find(*v.start), std::string::npos) << unit << "." << v.name << ": " << v.description;
            ++checked;
        }
    }
    EXPECT_EQ(checked, 4);  // FxLMS and feedback FxLMS: secondary; RLS: secondary and coupling
}

// NLMS with white input reaches a misalignment of about mu / (2 - mu) times the power of what its
// L taps cannot explain (the response's tail beyond L, the sensor noise) over that of what they
// can, once the run is many time constants L / mu long (here 11 and more, a residue of e^-11).
double nlmsFloorDb(const std::vector<double>& truth, const controllers::ShippedPathEstimate& e,
                   double excitationStd, double noiseStd) {
    const auto energy = [](auto first, auto last) { return std::inner_product(first, last, first, 0.0); };
    const auto split = truth.begin() + std::ptrdiff_t(e.length);
    const double modelled = energy(truth.begin(), split);
    const double unexplained = energy(split, truth.end()) + noiseStd * noiseStd / (excitationStd * excitationStd);
    return 10.0 * std::log10(e.stepSize / (2.0 - e.stepSize) * unexplained / modelled);
}

TEST(ShippedPathEstimates, AreTheAdaptiveStudyPlantsPathsAsNlmsIdentifiesThem) {
    const auto urdf = packedUnit("ThreeCartPlant")->resourceDirectory() / "adaptive_study.urdf";
    const lti::StateSpace plant = plant::plantModel(plant::loadStructure(urdf));
    const auto& resources = packedUnit("FxlmsController")->resourceDirectory();  // it ships all three
    const controllers::PathIdentificationSettings settings;  // the excitation and noise the tool used
    for (const controllers::ShippedPathEstimate& e : controllers::kShippedPathEstimates) {
        const auto estimate = adaptive::readFirFile(resources / e.file).taps;
        ASSERT_EQ(estimate.size(), e.length) << e.file;
        ASSERT_GE(double(e.samples) * e.stepSize / double(e.length), 10.0) << e.file << ": too short to converge";
        // 8 L taps hold all but a negligible part of the response (the paths decay within 4 s).
        const auto truth = lti::heldPulseResponse(lti::selectSignals(plant, {e.acceleration}, {e.input}),
                                                  1.0 / adaptive::studySampleRate, 8 * e.length);
        const double floorDb = nlmsFloorDb(truth, e, settings.excitationStd, settings.sensorNoiseStd);
        const double measuredDb =
            adaptive::misalignmentDb(estimate, std::vector<double>(truth.begin(), truth.begin() + std::ptrdiff_t(e.length)));
        RecordProperty(std::string(e.file) + "_misalignment_db", std::to_string(measuredDb));
        RecordProperty(std::string(e.file) + "_floor_db", std::to_string(floorDb));
        // The floor treats the tail as white noise; it is the input's own past, coloured by the
        // path's resonance, and one run fluctuates around the floor by several dB (the 800-tap
        // secondary path with excitation seeds 1 to 8: -16.9 to -23.4 dB, floor -20.8 dB; the
        // shipped files are 1.1 to 2.6 dB above theirs). Within a factor 4 (6 dB) of it; another
        // plant's path, or another input or output, would be near 0 dB or above.
        EXPECT_LT(measuredDb, floorDb + 6.0) << e.file << ": floor " << floorDb << " dB";
    }
}

}  // namespace
}  // namespace avcosim::adaptive_units_test
