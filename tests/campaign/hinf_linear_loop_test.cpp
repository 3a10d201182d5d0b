// The campaign's stability verdict from the co-simulated run against linear theory: for the
// H-infinity controller on sampled plants without input delay, the sampled loop as co-simulated
// (core/comparison_design/sampled_loop.hpp: Gauss-Seidel at 1/1600 s, plant first) is stable
// exactly when its spectral radius is below 1. The design leaves the nominal loop's radius at
// about 0.9955, so the sampled plants' radii lie close to 1 on both sides.
#include "core/comparison_design/sampled_loop.hpp"
#include "core/lti/state_space_json.hpp"
#include "core/plant/linear_models.hpp"
#include "core/plant/structure_loader.hpp"
#include "master/campaign/campaign_cases.hpp"
#include "master/campaign/case_runner.hpp"
#include "master/studies/common/fmu_locator.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace avcosim;
using namespace avcosim::campaign;

// Plants with a radius within this of 1 are skipped. Over a 6 s run the halves of the scored window
// [2, 6] s are 3200 samples apart: a mode of radius 1 + 5e-4 grows by e^1.6 = 5 between them, well
// above the verdict's limit of 2; one of radius 1 - 5e-4 decays by as much.
constexpr double kRadiusMargin = 5e-4;

// The structure with the sample's values, as the plant unit's overrides set them.
plant::Structure sampledStructure(plant::Structure s, const PlantSample& p) {
    for (std::size_t i = 0; i < p.mass.size(); ++i) s.carts[i].mass = p.mass[i];
    for (std::size_t i = 0; i < p.stiffness.size(); ++i) {
        s.springs[i].stiffness = p.stiffness[i];
        s.springs[i].damping = p.damping[i];
    }
    s.actuator.gain = p.actuatorGain;
    s.actuator.pole = p.actuatorPole;
    return s;
}

TEST(HinfLinearLoop, TheRunsVerdictIsTheSampledLoopsStability) {
    const auto folder = std::filesystem::temp_directory_path() / "avcosim_campaign_hinf_linear_loop";
    std::filesystem::remove_all(folder);
    const CampaignSettings settings{.samples = 16, .seed = 1, .stopTime = 6.0};
    const CaseRunner runner(settings, folder);
    const lti::StateSpace controller = lti::readStateSpaceJson(folder / "robust_controller.json");
    const plant::Structure nominal = plant::loadStructure(master::plantStructureFile("adaptive_study"));
    std::size_t compared = 0, unstable = 0;
    for (std::size_t p = 0; p < settings.samples; ++p) {
        const PlantSample sample = runner.plant(p);
        if (sample.delaySamples != 0) continue;
        const double radius = comparison_design::sampledLoopSpectralRadius(
            plant::plantModel(sampledStructure(nominal, sample)), "u", {"a1", "a2"}, controller, 1.0 / 1600.0);
        if (std::abs(radius - 1.0) < kRadiusMargin) continue;
        const std::size_t hinfNoise = (p * kDisturbances.size() + 1) * kControllers.size() + 1;
        const CaseResult r = runner.run(hinfNoise, false);
        ASSERT_NE(r.status, CaseStatus::failed) << r.message;
        EXPECT_EQ(r.status == CaseStatus::stable, radius < 1.0) << "plant " << p << ": spectral radius " << radius
                                                                << ", " << caseStatusName(r.status) << " " << r.message;
        ++compared;
        unstable += radius > 1.0;
    }
    // The seed's first 16 plants hold loops of both kinds (the check would be empty otherwise).
    EXPECT_GT(compared, 4u);
    EXPECT_GT(unstable, 0u);
    EXPECT_LT(unstable, compared);
    std::filesystem::remove_all(folder);
}

}  // namespace
