#include "master/campaign/plant_sample.hpp"

#include "master/campaign/case_seed.hpp"
#include "master/studies/common/study_systems.hpp"

#include <stdexcept>

namespace avcosim::campaign {

namespace {

// nominal (1 + r (2 u - 1)) with u uniform in [0, 1).
double within(double nominal, double relative, UniformStream& draw) {
    return nominal * (1.0 + relative * (2.0 * draw.next() - 1.0));
}

std::string indexed(const char* prefix, std::size_t i) { return prefix + std::to_string(i + 1); }

}  // namespace

std::string springSamplingName(SpringSampling sampling) {
    return sampling == SpringSampling::tied ? "tied" : "independent";
}

SpringSampling parseSpringSampling(const std::string& name) {
    if (name == "independent") return SpringSampling::independent;
    if (name == "tied") return SpringSampling::tied;
    throw std::invalid_argument("spring sampling '" + name + "' is not one of independent, tied");
}

PlantSample nominalPlant(const plant::Structure& structure) {
    PlantSample p;
    if (structure.carts.size() != p.mass.size() || structure.springs.size() != p.stiffness.size())
        throw std::invalid_argument("structure '" + structure.name + "' has " + std::to_string(structure.carts.size()) +
                                    " carts and " + std::to_string(structure.springs.size()) +
                                    " springs; the campaign samples 3 carts and 4 springs");
    for (std::size_t i = 0; i < p.mass.size(); ++i) p.mass[i] = structure.carts[i].mass;
    for (std::size_t i = 0; i < p.stiffness.size(); ++i) {
        p.stiffness[i] = structure.springs[i].stiffness;
        p.damping[i] = structure.springs[i].damping;
    }
    p.actuatorGain = structure.actuator.gain;
    p.actuatorPole = structure.actuator.pole;
    return p;
}

PlantSample samplePlant(const PlantSample& nominal, std::uint64_t campaignSeed, std::uint64_t plantIndex,
                        SpringSampling springs) {
    UniformStream draw(caseSeed(campaignSeed, plantIndex, CaseStream::plantParameters));
    PlantSample p = nominal;
    // A fixed order of draws: the same plant whatever else the campaign holds.
    if (springs == SpringSampling::tied) {
        const double k = within(1.0, kRanges.stiffness, draw), b = within(1.0, kRanges.damping, draw);
        for (std::size_t i = 0; i < p.stiffness.size(); ++i) {
            p.stiffness[i] = nominal.stiffness[i] * k;
            p.damping[i] = nominal.damping[i] * b;
        }
    } else {
        for (double& k : p.stiffness) k = within(k, kRanges.stiffness, draw);
        for (double& b : p.damping) b = within(b, kRanges.damping, draw);
    }
    for (double& m : p.mass) m = within(m, kRanges.mass, draw);
    p.actuatorGain = within(nominal.actuatorGain, kRanges.actuatorGain, draw);
    p.actuatorPole = within(nominal.actuatorPole, kRanges.actuatorPole, draw);
    p.delaySamples = static_cast<int>(draw.next() * (kRanges.maxDelaySamples + 1));
    return p;
}

master::ThreeCartPlantSettings plantSettings(const PlantSample& sample, std::int64_t noiseSeed, double step) {
    master::ThreeCartPlantSettings s = master::adaptivePlantSettings(noiseSeed);
    s.springStiffness.assign(sample.stiffness.begin(), sample.stiffness.end());
    s.springDamping.assign(sample.damping.begin(), sample.damping.end());
    s.cartMass.assign(sample.mass.begin(), sample.mass.end());
    s.actuatorGain = sample.actuatorGain;
    s.actuatorPole = sample.actuatorPole;
    if (sample.delaySamples > 0) {
        s.inputDelay = sample.delaySamples * step;
        // One step more than the delay spans: the buffer also holds the current command.
        s.delayBufferLength = sample.delaySamples + 1;
    }
    return s;
}

nlohmann::ordered_json toJson(const PlantSample& sample) {
    nlohmann::ordered_json j;
    for (std::size_t i = 0; i < sample.stiffness.size(); ++i) j[indexed("k", i)] = sample.stiffness[i];
    for (std::size_t i = 0; i < sample.damping.size(); ++i) j[indexed("b", i)] = sample.damping[i];
    for (std::size_t i = 0; i < sample.mass.size(); ++i) j[indexed("m", i)] = sample.mass[i];
    j["actuatorGain"] = sample.actuatorGain;
    j["actuatorPole"] = sample.actuatorPole;
    j["delaySamples"] = sample.delaySamples;
    return j;
}

}  // namespace avcosim::campaign
