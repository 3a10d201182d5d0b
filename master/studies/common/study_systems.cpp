#include "master/studies/common/study_systems.hpp"

#include "master/studies/common/fmu_locator.hpp"

namespace avcosim::master {

ThreeCartPlantSettings adaptivePlantSettings(std::int64_t noiseSeed) {
    return {.structure = "adaptive_study", .sensorNoiseStd = kSensorNoiseStd, .noiseSeed = noiseSeed};
}

SsdComponent plantUnit(const ThreeCartPlantSettings& settings) {
    using C = ConnectorKind;
    const auto real = SsdType::Real;
    return {"plant",
            packedFmu("ThreeCartPlant").string(),
            {{"u", C::Input, real}, {"d", C::Input, real}, {"am1", C::Output, real}, {"am2", C::Output, real}},
            parameterBindings(settings)};
}

SsdComponent adaptivePlant(std::int64_t noiseSeed) { return plantUnit(adaptivePlantSettings(noiseSeed)); }

SsdComponent disturbanceUnit(const DisturbanceSourceSettings& settings) {
    return {"disturbance",
            packedFmu("DisturbanceSource").string(),
            {{"d", ConnectorKind::Output, SsdType::Real}},
            parameterBindings(settings)};
}

}  // namespace avcosim::master
