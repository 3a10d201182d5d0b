// What one campaign case gives: how it ended and its figures over the scored window. A case that
// failed (an error from a unit, the master or the set-up) keeps its error message; one that ran
// but is judged unstable keeps the reason. One JSON line per case in the results files.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <optional>
#include <string>

namespace avcosim::campaign {

enum class CaseStatus { stable, unstable, failed };

// "stable", "unstable", "failed"; the parser throws std::invalid_argument for anything else.
std::string caseStatusName(CaseStatus status);
CaseStatus parseCaseStatus(const std::string& name);

struct CaseFigures {
    double residualVariance = 0.0;  // of am2, (m/s^2)^2
    double forceRms = 0.0;          // of the actuator force fs, N
    double commandRms = 0.0;        // of the command u
    double growth = 0.0;            // RMS of am2 over the window's second half / over its first half
};

struct CaseResult {
    std::size_t index = 0;
    CaseStatus status = CaseStatus::failed;
    std::string message;                 // failed: the error; unstable: why; stable: empty
    std::optional<CaseFigures> figures;  // absent when the run failed
    double seconds = 0.0;                // wall clock of the case (a timing: left out of campaign.json)
};

// withTiming false: without "seconds", so that identical cases give identical JSON.
nlohmann::ordered_json toJson(const CaseResult& result, bool withTiming);
// Throws std::invalid_argument naming a missing or mistyped key.
CaseResult caseResultFromJson(const nlohmann::json& json);

}  // namespace avcosim::campaign
