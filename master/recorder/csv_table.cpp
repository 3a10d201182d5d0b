#include "master/recorder/csv_table.hpp"

#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace avcosim::master {

namespace {
// Fields separated by commas; a field in double quotes may hold commas and doubled quotes
// (RFC 4180), as the recorder writes structured names.
std::vector<std::string> splitFields(const std::string& line) {
    std::vector<std::string> fields(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
            fields.back() += '"';
            ++i;
        } else if (c == '"') {
            quoted = !quoted;
        } else if (c == ',' && !quoted) {
            fields.emplace_back();
        } else {
            fields.back() += c;
        }
    }
    return fields;
}
}  // namespace

CsvTable CsvTable::read(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) throw std::runtime_error("cannot open CSV file " + file.string());
    CsvTable table;
    table.file_ = file;
    std::string line;
    if (!std::getline(in, line)) throw std::runtime_error(file.string() + ": empty CSV file");
    table.names_ = splitFields(line);
    table.columns_.resize(table.names_.size());
    for (std::size_t lineNumber = 2; std::getline(in, line); ++lineNumber) {
        if (line.empty()) continue;
        const auto fields = splitFields(line);
        const std::string where = file.string() + ":" + std::to_string(lineNumber);
        if (fields.size() != table.names_.size())
            throw std::runtime_error(where + ": " + std::to_string(fields.size()) + " fields, header has " +
                                     std::to_string(table.names_.size()));
        for (std::size_t i = 0; i < fields.size(); ++i) {
            char* end = nullptr;
            const double v = std::strtod(fields[i].c_str(), &end);
            if (fields[i].empty() || *end != '\0')
                throw std::runtime_error(where + ": '" + fields[i] + "' is not a number");
            table.columns_[i].push_back(v);
        }
    }
    return table;
}

const std::vector<double>& CsvTable::column(const std::string& name) const {
    for (std::size_t i = 0; i < names_.size(); ++i)
        if (names_[i] == name) return columns_[i];
    std::string known;
    for (const auto& n : names_) known += (known.empty() ? "" : ", ") + n;
    throw std::runtime_error(file_.string() + " has no column '" + name + "' (columns: " + known + ")");
}

}  // namespace avcosim::master
