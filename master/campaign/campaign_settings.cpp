#include "master/campaign/campaign_settings.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace avcosim::campaign {

void CampaignSettings::validate() const {
    if (samples == 0) throw std::invalid_argument("--samples must be at least 1");
    if (!std::isfinite(stopTime) || stopTime < 1.0)
        throw std::invalid_argument("--stop-time must be at least 1 s, got " + std::to_string(stopTime));
}

master::Window scoredWindow(const CampaignSettings& settings) {
    return {settings.stopTime / 3.0, settings.stopTime};
}

nlohmann::ordered_json toJson(const CampaignSettings& s) {
    return {{"samples", s.samples}, {"seed", s.seed}, {"stop_time", s.stopTime},
            {"springs", springSamplingName(s.springs)}};
}

CampaignSettings campaignSettingsFromJson(const nlohmann::json& json) {
    try {
        CampaignSettings s;
        s.samples = json.at("samples").get<std::size_t>();
        s.seed = json.at("seed").get<std::uint64_t>();
        s.stopTime = json.at("stop_time").get<double>();
        s.springs = parseSpringSampling(json.at("springs").get<std::string>());
        return s;
    } catch (const nlohmann::json::exception& e) {
        throw std::invalid_argument(std::string("campaign settings: ") + e.what());
    }
}

}  // namespace avcosim::campaign
