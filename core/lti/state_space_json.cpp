#include "core/lti/state_space_json.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <optional>
#include <stdexcept>

namespace avcosim::lti {
namespace {

// A matrix as read from the file: its column count is unknown when it has no rows.
struct ParsedMatrix {
    Eigen::MatrixXd values;
    std::optional<Eigen::Index> cols;
};

[[noreturn]] void fail(const std::string& source, const std::string& what) {
    throw std::invalid_argument(source + ": " + what);
}

std::string shape(Eigen::Index rows, Eigen::Index cols) {
    return std::to_string(rows) + "x" + std::to_string(cols);
}

ParsedMatrix parseMatrix(const nlohmann::json& document, const char* key, const std::string& source) {
    if (!document.contains(key)) fail(source, std::string("missing key \"") + key + "\"");
    const auto& rows = document.at(key);
    if (!rows.is_array()) fail(source, std::string("\"") + key + "\" must be an array of rows");
    ParsedMatrix parsed;
    if (rows.empty()) {
        parsed.values.resize(0, 0);
        return parsed;
    }
    for (std::size_t i = 0; i < rows.size(); ++i) {
        if (!rows[i].is_array())
            fail(source, std::string(key) + " row " + std::to_string(i) + " is not an array");
        if (rows[i].size() != rows[0].size())
            fail(source, std::string(key) + " is ragged: row 0 has " + std::to_string(rows[0].size()) +
                             " entries, row " + std::to_string(i) + " has " + std::to_string(rows[i].size()));
    }
    parsed.cols = static_cast<Eigen::Index>(rows[0].size());
    parsed.values.resize(static_cast<Eigen::Index>(rows.size()), *parsed.cols);
    for (std::size_t i = 0; i < rows.size(); ++i) {
        for (std::size_t j = 0; j < rows[i].size(); ++j) {
            const auto& entry = rows[i][j];
            const std::string where = std::string(key) + "(" + std::to_string(i) + "," + std::to_string(j) + ")";
            if (!entry.is_number()) fail(source, where + " is not a number: " + entry.dump());
            const double value = entry.get<double>();
            if (!std::isfinite(value)) fail(source, where + " is not finite");
            parsed.values(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = value;
        }
    }
    return parsed;
}

std::vector<std::string> parseNames(const nlohmann::json& document, const char* key, const std::string& source) {
    if (!document.contains(key)) return {};
    const auto& names = document.at(key);
    if (!names.is_array()) fail(source, std::string("\"") + key + "\" must be an array of strings");
    std::vector<std::string> result;
    for (const auto& name : names) {
        if (!name.is_string()) fail(source, std::string("\"") + key + "\" holds a non-string: " + name.dump());
        result.push_back(name.get<std::string>());
    }
    return result;
}

// The first known size among the candidates (matrices with rows, then the name list).
Eigen::Index firstKnown(std::initializer_list<std::optional<Eigen::Index>> candidates, Eigen::Index fallback) {
    for (const auto& c : candidates)
        if (c) return *c;
    return fallback;
}

// Gives an empty [] its inferred shape, or checks a written matrix against the expected one.
void shapeMatrix(ParsedMatrix& m, const char* name, Eigen::Index rows, Eigen::Index cols, const std::string& source) {
    if (!m.cols) {
        if (rows * cols != 0)
            fail(source, std::string(name) + " is [] but must be " + shape(rows, cols) +
                             " to match the other matrices");
        m.values.resize(rows, cols);
        return;
    }
    if (m.values.rows() != rows || m.values.cols() != cols)
        fail(source, std::string(name) + " is " + shape(m.values.rows(), m.values.cols()) + " but must be " +
                         shape(rows, cols));
}

nlohmann::json matrixToJson(const Eigen::MatrixXd& m) {
    auto rows = nlohmann::json::array();
    if (m.size() == 0) return rows;
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
        auto row = nlohmann::json::array();
        for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
        rows.push_back(std::move(row));
    }
    return rows;
}

}  // namespace

StateSpace stateSpaceFromJson(const nlohmann::json& document, const std::string& source) {
    if (!document.is_object()) fail(source, "the document must be a JSON object with keys A, B, C, D");
    auto A = parseMatrix(document, "A", source);
    auto B = parseMatrix(document, "B", source);
    auto C = parseMatrix(document, "C", source);
    auto D = parseMatrix(document, "D", source);
    StateSpace sys;
    sys.inputs = parseNames(document, "inputs", source);
    sys.outputs = parseNames(document, "outputs", source);

    const Eigen::Index n = A.values.rows();
    auto rowsOf = [](const ParsedMatrix& m) { return m.cols ? std::optional(m.values.rows()) : std::nullopt; };
    auto namesOf = [](const std::vector<std::string>& v) {
        return v.empty() ? std::nullopt : std::optional(static_cast<Eigen::Index>(v.size()));
    };
    const Eigen::Index m = firstKnown({B.cols, D.cols, namesOf(sys.inputs)}, 0);
    const Eigen::Index p = firstKnown({rowsOf(C), rowsOf(D), namesOf(sys.outputs)}, 0);
    shapeMatrix(A, "A", n, n, source);
    shapeMatrix(B, "B", n, m, source);
    shapeMatrix(C, "C", p, n, source);
    shapeMatrix(D, "D", p, m, source);
    sys.A = std::move(A.values);
    sys.B = std::move(B.values);
    sys.C = std::move(C.values);
    sys.D = std::move(D.values);

    if (document.contains("sample_time")) {
        const auto& ts = document.at("sample_time");
        if (!ts.is_number()) fail(source, "\"sample_time\" is not a number: " + ts.dump());
        sys.sampleTime = ts.get<double>();
        if (!std::isfinite(sys.sampleTime) || sys.sampleTime < 0.0)
            fail(source, "\"sample_time\" must be 0 (continuous) or a positive period, not " + ts.dump());
    }
    try {
        sys.validate();
    } catch (const std::invalid_argument& e) {
        fail(source, e.what());
    }
    return sys;
}

std::string readStateSpaceText(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw std::runtime_error(file.string() + ": cannot open the state-space file");
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw std::runtime_error(file.string() + ": cannot read the state-space file");
    return std::move(text).str();
}

StateSpace parseStateSpaceJson(std::string_view text, const std::string& source) {
    nlohmann::json document;
    try {
        document = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {  // syntax errors and number overflow
        fail(source, std::string("not valid JSON: ") + e.what());
    }
    return stateSpaceFromJson(document, source);
}

StateSpace readStateSpaceJson(const std::filesystem::path& file) {
    return parseStateSpaceJson(readStateSpaceText(file), file.string());
}

nlohmann::json stateSpaceToJson(const StateSpace& system) {
    system.validate();
    for (const auto* m : {&system.A, &system.B, &system.C, &system.D})
        if (!m->allFinite()) throw std::invalid_argument("state space to JSON: a matrix holds NaN or Inf");
    return {{"A", matrixToJson(system.A)},    {"B", matrixToJson(system.B)},
            {"C", matrixToJson(system.C)},    {"D", matrixToJson(system.D)},
            {"inputs", system.inputs},        {"outputs", system.outputs},
            {"sample_time", system.sampleTime}};
}

void writeStateSpaceJson(const StateSpace& system, const std::filesystem::path& file) {
    const auto document = stateSpaceToJson(system);
    std::ofstream out(file);
    if (!out) throw std::runtime_error(file.string() + ": cannot write the state-space file");
    out << document.dump(1) << '\n';
    if (!out) throw std::runtime_error(file.string() + ": writing the state-space file failed");
}

}  // namespace avcosim::lti
