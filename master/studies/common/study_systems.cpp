#include "master/studies/common/study_systems.hpp"

#include "master/studies/common/fmu_locator.hpp"

namespace avcosim::master {

SsdComponent adaptivePlant(std::int64_t noiseSeed) {
    using C = ConnectorKind;
    const auto real = SsdType::Real;
    ThreeCartPlantSettings plant{.structure = "adaptive_study", .sensorNoiseStd = kSensorNoiseStd, .noiseSeed = noiseSeed};
    return {"plant",
            packedFmu("ThreeCartPlant").string(),
            {{"u", C::Input, real}, {"d", C::Input, real}, {"am1", C::Output, real}, {"am2", C::Output, real}},
            parameterBindings(plant)};
}

SsdComponent disturbanceUnit(const DisturbanceSourceSettings& settings) {
    return {"disturbance",
            packedFmu("DisturbanceSource").string(),
            {{"d", ConnectorKind::Output, SsdType::Real}},
            parameterBindings(settings)};
}

}  // namespace avcosim::master
