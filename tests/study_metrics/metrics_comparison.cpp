#include "tests/study_metrics/metrics_comparison.hpp"

#include <algorithm>
#include <cmath>

namespace avcosim::study_metrics {

namespace {

bool endsWith(const std::string& text, const std::string& suffix) {
    return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string joined(const std::vector<std::string>& path) {
    std::string text;
    for (const auto& key : path) text += (text.empty() ? "" : ".") + key;
    return text.empty() ? "(root)" : text;
}

bool numbersAgree(double a, double b, double tolerance) {
    if (a == b) return true;
    return std::abs(a - b) <= tolerance * std::max(std::abs(a), std::abs(b));
}

class Comparer {
public:
    explicit Comparer(double tolerance) : tolerance_(tolerance) {}

    void compare(const nlohmann::json& a, const nlohmann::json& b, std::vector<std::string>& path) {
        if (a.is_object() && b.is_object()) return compareObjects(a, b, path);
        if (a.is_array() && b.is_array()) return compareArrays(a, b, path);
        if (isTiming(path)) {
            ++result_.timingsSkipped;
            return;
        }
        ++result_.compared;
        const bool same = a.is_number() && b.is_number() ? numbersAgree(a.get<double>(), b.get<double>(), tolerance_)
                                                         : a == b;
        if (!same) result_.differences.push_back(joined(path) + ": " + a.dump() + " vs " + b.dump());
    }

    Comparison result() && { return std::move(result_); }

private:
    void compareObjects(const nlohmann::json& a, const nlohmann::json& b, std::vector<std::string>& path) {
        for (const auto& [key, value] : a.items()) {
            path.push_back(key);
            if (b.contains(key)) compare(value, b.at(key), path);
            else result_.differences.push_back(joined(path) + ": only before");
            path.pop_back();
        }
        for (const auto& [key, value] : b.items()) {
            if (a.contains(key)) continue;
            path.push_back(key);
            result_.differences.push_back(joined(path) + ": only after");
            path.pop_back();
        }
    }

    void compareArrays(const nlohmann::json& a, const nlohmann::json& b, std::vector<std::string>& path) {
        if (a.size() != b.size()) {
            result_.differences.push_back(joined(path) + ": " + std::to_string(a.size()) + " items vs " +
                                          std::to_string(b.size()));
            return;
        }
        for (std::size_t i = 0; i < a.size(); ++i) {
            std::string index = "[";
            index += std::to_string(i);
            path.push_back(index + ']');
            compare(a[i], b[i], path);
            path.pop_back();
        }
    }

    double tolerance_;
    Comparison result_;
};

}  // namespace

bool isTiming(const std::vector<std::string>& path) {
    for (const auto& key : path)
        if (endsWith(key, "seconds") || endsWith(key, "seconds_per_sample")) return true;
    const auto figures = std::find(path.begin(), path.end(), "figures");
    if (figures == path.end() || figures + 1 == path.end()) return false;
    const std::string& figure = *(figures + 1);
    return endsWith(figure, "_synthesis_time") || figure == "clock_read_time" || endsWith(figure, "_step_time") ||
           endsWith(figure, "_time_per_sample");
}

Comparison compareMetrics(const nlohmann::json& before, const nlohmann::json& after, double relativeTolerance) {
    Comparer comparer(relativeTolerance);
    std::vector<std::string> path;
    comparer.compare(before, after, path);
    return std::move(comparer).result();
}

}  // namespace avcosim::study_metrics
