#include "studies/adaptive/study_systems.hpp"

#include "studies/fmu_locator.hpp"


namespace avcosim::master::adaptive_study {

SsdComponent adaptivePlant(std::int64_t noiseSeed) {
    using C = ConnectorKind;
    const auto real = SsdType::Real;
    return {"plant",
            packedFmu("ThreeCartPlant").string(),
            {{"u", C::Input, real}, {"d", C::Input, real}, {"am1", C::Output, real}, {"am2", C::Output, real}},
            {{"structure", SsdType::String, "adaptive_study"},
             {"sensorNoiseStd", real, parameterText(kSensorNoiseStd)},
             {"noiseSeed", SsdType::Integer, std::to_string(noiseSeed)}}};
}

}  // namespace avcosim::master::adaptive_study
