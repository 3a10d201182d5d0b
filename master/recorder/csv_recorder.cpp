#include "master/recorder/csv_recorder.hpp"

#include <algorithm>
#include <charconv>
#include <stdexcept>

namespace avcosim::master {

namespace {

// RFC 4180: structured FMI names such as a[1,2] carry commas; such a field goes in quotes, with
// quotes doubled.
std::string headerField(const std::string& name) {
    if (name.find_first_of(",\"\n\r") == std::string::npos) return name;
    std::string quoted = "\"";
    for (const char c : name) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + '"';
}

// The longest field of a row: "%.17g" of a negative number with a three-digit exponent
// ("-1.2345678901234567e-308", 24 characters) and its comma.
constexpr std::size_t kMaxFieldBytes = 25;

std::string headerLine(const std::vector<std::string>& columnNames) {
    std::string line = "time";
    for (const auto& name : columnNames) line += ',' + headerField(name);
    return line + '\n';
}

std::filesystem::path createdParent(const std::filesystem::path& file) {
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
    return file;
}

// Appends value as "%.17g" would print it (std::to_chars, general format, 17 digits).
void appendNumber(CrashSafeFile& file, double value) {
    char* start = file.reserve(kMaxFieldBytes);
    const auto end = std::to_chars(start, start + kMaxFieldBytes, value, std::chars_format::general, 17).ptr;
    file.advance(static_cast<std::size_t>(end - start));
}

}  // namespace

CsvRecorder::CsvRecorder(const std::filesystem::path& file, const std::vector<std::string>& columnNames)
    : path_(file),
      columns_(columnNames.size()),
      file_(createdParent(file), std::max(headerLine(columnNames).size(), (columns_ + 1) * kMaxFieldBytes + 1)) {
    file_.append(headerLine(columnNames));
    file_.commit();
}

CsvRecorder::~CsvRecorder() = default;

void CsvRecorder::writeRow(double time, std::span<const double> values) {
    if (values.size() != columns_)
        throw std::logic_error("CSV row of " + std::to_string(values.size()) + " values for " +
                               std::to_string(columns_) + " columns");
    appendNumber(file_, time);
    for (double v : values) {
        file_.append(",");
        appendNumber(file_, v);
    }
    file_.append("\n");
    file_.commit();
}

void CsvRecorder::flush() { file_.flush(); }

}  // namespace avcosim::master
