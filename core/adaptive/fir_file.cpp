#include "core/adaptive/fir_file.hpp"

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

namespace avcosim::adaptive {

namespace {

bool isJsonPath(const std::filesystem::path& path) { return path.extension() == ".json"; }

[[noreturn]] void refuse(const std::filesystem::path& path, const std::string& why) {
    throw FirFileError("FIR file '" + path.string() + "': " + why);
}

std::string trimmed(const std::string& s) {
    const auto first = s.find_first_not_of(" \t\r");
    if (first == std::string::npos) return {};
    return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

// The whole of text must be one finite number.
bool parseFinite(const std::string& text, double& value) {
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    return ec == std::errc() && ptr == end && std::isfinite(value);
}

void checkSampleRate(const std::filesystem::path& path, double rate) {
    if (!(rate > 0.0) || !std::isfinite(rate))
        refuse(path, "sample rate must be a positive number of Hz");
}

FirModel readText(const std::filesystem::path& path, std::istream& in) {
    static const std::string rateKey = "sample_rate:";
    FirModel model;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        const std::string content = trimmed(line);
        if (content.empty()) continue;
        if (content[0] == '#') {
            const std::string comment = trimmed(content.substr(1));
            if (comment.rfind(rateKey, 0) == 0) {
                if (!parseFinite(trimmed(comment.substr(rateKey.size())), model.sampleRate))
                    refuse(path, "line " + std::to_string(number) + ": sample rate is not a number");
                checkSampleRate(path, model.sampleRate);
            }
            continue;
        }
        double tap = 0.0;
        if (!parseFinite(content, tap))
            refuse(path, "line " + std::to_string(number) + ": '" + content +
                             "' is not one finite coefficient");
        model.taps.push_back(tap);
    }
    return model;
}

FirModel readJson(const std::filesystem::path& path, std::istream& in) {
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(in);
    } catch (const nlohmann::json::parse_error& e) {
        refuse(path, std::string("not valid JSON: ") + e.what());
    }
    if (!doc.is_object() || !doc.contains("taps") || !doc["taps"].is_array())
        refuse(path, "expected an object with an array \"taps\"");
    FirModel model;
    for (std::size_t k = 0; k < doc["taps"].size(); ++k) {
        const auto& tap = doc["taps"][k];
        if (!tap.is_number() || !std::isfinite(tap.get<double>()))
            refuse(path, "taps[" + std::to_string(k) + "] is not a finite number");
        model.taps.push_back(tap.get<double>());
    }
    if (doc.contains("sample_rate")) {
        if (!doc["sample_rate"].is_number()) refuse(path, "\"sample_rate\" is not a number");
        model.sampleRate = doc["sample_rate"].get<double>();
        checkSampleRate(path, model.sampleRate);
    }
    return model;
}

}  // namespace

FirModel readFirFile(const std::filesystem::path& path) {
    std::ifstream in(path);
    if (!in) refuse(path, "cannot be opened for reading");
    FirModel model = isJsonPath(path) ? readJson(path, in) : readText(path, in);
    if (model.taps.empty()) refuse(path, "holds no coefficients");
    return model;
}

void writeFirFile(const std::filesystem::path& path, const FirModel& model) {
    if (model.taps.empty()) refuse(path, "refusing to write a filter with no coefficients");
    for (std::size_t k = 0; k < model.taps.size(); ++k)
        if (!std::isfinite(model.taps[k]))
            refuse(path, "refusing to write: tap " + std::to_string(k) + " is not finite");
    if (model.sampleRate != 0.0) checkSampleRate(path, model.sampleRate);

    std::ostringstream text;
    text.precision(std::numeric_limits<double>::max_digits10);
    if (isJsonPath(path)) {
        nlohmann::json doc;
        doc["taps"] = model.taps;
        if (model.sampleRate > 0.0) doc["sample_rate"] = model.sampleRate;
        text << doc.dump() << '\n';
    } else {
        text << "# FIR coefficients, one per line, h0 first\n";
        if (model.sampleRate > 0.0) text << "# sample_rate: " << model.sampleRate << '\n';
        for (double tap : model.taps) text << tap << '\n';
    }
    std::ofstream out(path, std::ios::trunc);
    if (!out) refuse(path, "cannot be opened for writing");
    out << text.str();
    out.close();
    if (!out) refuse(path, "writing failed (disk full or no permission?)");
}

void requireSampleRate(const FirModel& model, double expectedHz, const std::filesystem::path& source) {
    if (model.sampleRate != 0.0 && model.sampleRate != expectedHz) {
        std::ostringstream why;
        why << "sampled at " << model.sampleRate << " Hz, but this filter runs at " << expectedHz << " Hz";
        refuse(source, why.str());
    }
}

}  // namespace avcosim::adaptive
