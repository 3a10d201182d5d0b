// One sampled variation of the comparison plant (the adaptive-study structure at 1600 Hz) and how
// it is drawn. Ranges, relative to the structure file's values, uniform:
//  - stiffness k of each spring +-25 % and damping b of each damper +-20 %: the relative ranges
//    the study gives its robust plant (Annex A: k 1.5-2.5 around 2, b 0.008-0.012 around 0.01);
//  - cart masses +-10 %: masses are weighed, so known better than the joints; 10 % is an added
//    sensor or payload;
//  - actuator gain and pole +-20 %: an inertial actuator's force constant and suspension corner
//    vary by that much with temperature, amplifier and mounting;
//  - transport delay 0 or 1 sample (1/1600 s), each with probability 1/2: the plant unit delays
//    by whole communication steps (the latest command at or before t - delay), so a delay within
//    one sample is 0 or one step and nothing in between.
// With tied springs the four springs share one k and the four dampers one b (drawn in the same
// ranges), the uncertainty model of the study's mu designs; independent, each its own.
#pragma once

#include "core/plant/structure.hpp"
#include "master/studies/common/unit_settings.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <string>

namespace avcosim::campaign {

enum class SpringSampling { independent, tied };

// "independent", "tied"; the parser throws std::invalid_argument for anything else.
std::string springSamplingName(SpringSampling sampling);
SpringSampling parseSpringSampling(const std::string& name);

struct PlantSample {
    std::array<double, 4> stiffness{};  // N/m, springs 1..4 of the structure file (unit k1..k4)
    std::array<double, 4> damping{};    // N s/m (b1..b4)
    std::array<double, 3> mass{};       // kg (m1..m3)
    double actuatorGain = 0.0;          // 1/s
    double actuatorPole = 0.0;          // 1/s
    int delaySamples = 0;               // whole communication steps on u
};

struct RelativeRanges {
    double stiffness = 0.25, damping = 0.20, mass = 0.10, actuatorGain = 0.20, actuatorPole = 0.20;
    int maxDelaySamples = 1;
};
inline constexpr RelativeRanges kRanges{};

// The structure's own values (no delay). Throws std::invalid_argument when it does not have
// three carts and four springs, the layout the plant unit's k1..k4 overrides address.
PlantSample nominalPlant(const plant::Structure& structure);

// Plant plantIndex of the campaign with this seed (case_seed.hpp: its own stream).
PlantSample samplePlant(const PlantSample& nominal, std::uint64_t campaignSeed, std::uint64_t plantIndex,
                        SpringSampling springs);

// The adaptive-study plant unit's settings with every sampled value as an override, the delay
// as delaySamples * step, and the sensor noise from noiseSeed.
master::ThreeCartPlantSettings plantSettings(const PlantSample& sample, std::int64_t noiseSeed, double step);

// Keyed by the unit's parameter names (k1..k4, b1..b4, m1..m3, actuatorGain, actuatorPole) and
// delaySamples, so a plant can be given to the unit as it is written.
nlohmann::ordered_json toJson(const PlantSample& sample);

}  // namespace avcosim::campaign
