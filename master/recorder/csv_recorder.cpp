#include "recorder/csv_recorder.hpp"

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

}  // namespace

CsvRecorder::CsvRecorder(const std::filesystem::path& file, const std::vector<std::string>& columnNames)
    : path_(file), columns_(columnNames.size()) {
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
    file_ = std::fopen(file.c_str(), "w");
    if (!file_) throw std::runtime_error("cannot create output file " + file.string());
    std::fputs("time", file_);
    for (const auto& name : columnNames) {
        std::fputc(',', file_);
        std::fputs(headerField(name).c_str(), file_);
    }
    std::fputc('\n', file_);
}

CsvRecorder::~CsvRecorder() {
    if (file_) std::fclose(file_);
}

void CsvRecorder::writeRow(double time, std::span<const double> values) {
    if (values.size() != columns_)
        throw std::logic_error("CSV row of " + std::to_string(values.size()) + " values for " +
                               std::to_string(columns_) + " columns");
    std::fprintf(file_, "%.17g", time);
    for (double v : values) std::fprintf(file_, ",%.17g", v);
    if (std::fputc('\n', file_) == EOF) throw std::runtime_error("cannot write to " + path_.string());
}

void CsvRecorder::flush() {
    if (std::fflush(file_) != 0) throw std::runtime_error("cannot write to " + path_.string());
}

}  // namespace avcosim::master
