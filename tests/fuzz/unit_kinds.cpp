#include "tests/fuzz/unit_kinds.hpp"

#include <stdexcept>

namespace avcosim::fuzz {

namespace {
// The adaptive units run at the study's 1600 Hz and refuse any other step.
constexpr double kAdaptiveStep = 1.0 / 1600.0;
}  // namespace

const std::vector<UnitKind>& unitKinds() {
    static const std::vector<UnitKind> kinds = {
        {"ThreeCartPlant", {{"structure", "adaptive_study"}, {"sensorNoiseStd", "0.01"}}, 0.01},
        {"DisturbanceSource", {{"kind", "coloured_noise"}}, 0.01},
        {"LtiController", {}, 0.01},
        {"NlmsIdentifier", {{"length", "16"}}, kAdaptiveStep},
        {"FxlmsController", {{"length", "16"}}, kAdaptiveStep},
        {"FeedbackFxlmsController", {{"length", "16"}}, kAdaptiveStep},
        {"RlsFeedforwardController", {{"order", "8"}}, kAdaptiveStep},
    };
    return kinds;
}

const UnitKind& unitKind(const std::string& id) {
    for (const auto& kind : unitKinds())
        if (kind.id == id) return kind;
    throw std::invalid_argument("no unit kind '" + id + "' to fuzz");
}

std::filesystem::path fmuFile(const UnitKind& kind) { return std::filesystem::path(AVCOSIM_FMU_DIR) / (kind.id + ".fmu"); }

}  // namespace avcosim::fuzz
