// The cases of a campaign and their numbering. Each plant is run under each disturbance with each
// controller: open loop (the reference of every attenuation), the comparison study's H-infinity
// design (LtiController.fmu) and its RLS feedforward with coupling compensation
// (RlsFeedforwardController.fmu). Case index = (plant * disturbances + disturbance) * controllers
// + controller, so a plant's cases are neighbours and a plant's open loop precedes its controllers.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

namespace avcosim::campaign {

inline constexpr std::array<std::string_view, 3> kControllers{"open", "hinf", "rls"};
inline constexpr std::array<std::string_view, 2> kDisturbances{"periodic", "coloured_noise"};
inline constexpr std::size_t kOpenLoop = 0;
inline constexpr std::size_t kCasesPerPlant = kControllers.size() * kDisturbances.size();

struct CaseKey {
    std::size_t index = 0;
    std::size_t plant = 0;
    std::size_t disturbance = 0;  // into kDisturbances
    std::size_t controller = 0;   // into kControllers
};

inline std::size_t caseCount(std::size_t plants) { return plants * kCasesPerPlant; }

inline CaseKey caseKey(std::size_t index) {
    return {index, index / kCasesPerPlant, index % kCasesPerPlant / kControllers.size(), index % kControllers.size()};
}

// The open-loop case with the same plant and disturbance (the case itself when it is open loop).
inline std::size_t openLoopCase(const CaseKey& key) { return key.index - key.controller + kOpenLoop; }

}  // namespace avcosim::campaign
