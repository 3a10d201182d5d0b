#include "master/campaign/case_result.hpp"

#include <stdexcept>

namespace avcosim::campaign {

std::string caseStatusName(CaseStatus status) {
    switch (status) {
    case CaseStatus::stable: return "stable";
    case CaseStatus::unstable: return "unstable";
    case CaseStatus::failed: break;
    }
    return "failed";
}

CaseStatus parseCaseStatus(const std::string& name) {
    for (const CaseStatus s : {CaseStatus::stable, CaseStatus::unstable, CaseStatus::failed})
        if (caseStatusName(s) == name) return s;
    throw std::invalid_argument("case status '" + name + "' is not one of stable, unstable, failed");
}

nlohmann::ordered_json toJson(const CaseResult& r, bool withTiming) {
    nlohmann::ordered_json j{{"case", r.index}, {"status", caseStatusName(r.status)}, {"message", r.message}};
    if (r.figures)
        j["figures"] = {{"residual_variance", r.figures->residualVariance},
                        {"force_rms", r.figures->forceRms},
                        {"command_rms", r.figures->commandRms},
                        {"growth", r.figures->growth}};
    if (withTiming) j["seconds"] = r.seconds;
    return j;
}

CaseResult caseResultFromJson(const nlohmann::json& j) {
    try {
        CaseResult r;
        r.index = j.at("case").get<std::size_t>();
        r.status = parseCaseStatus(j.at("status").get<std::string>());
        r.message = j.at("message").get<std::string>();
        if (j.contains("figures")) {
            const auto& f = j.at("figures");
            r.figures = CaseFigures{f.at("residual_variance").get<double>(), f.at("force_rms").get<double>(),
                                    f.at("command_rms").get<double>(), f.at("growth").get<double>()};
        }
        r.seconds = j.value("seconds", 0.0);
        return r;
    } catch (const nlohmann::json::exception& e) {
        throw std::invalid_argument(std::string("case result: ") + e.what());
    }
}

}  // namespace avcosim::campaign
