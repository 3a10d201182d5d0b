// Writes one CSV row per communication point: header "time,<names>" (a name holding a comma or a
// quote in double quotes, RFC 4180), values as %.17g so that
// every double reads back bit for bit. Rows go through a CrashSafeFile: written when its buffer
// fills, by flush() and on destruction, so an error mid-run keeps every row written before it,
// and a crash handler or a watchdog can still save every whole row when a unit crashes or hangs.
#pragma once

#include "master/recorder/crash_safe_file.hpp"

#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace avcosim::master {

class CsvRecorder {
public:
    // Throws std::runtime_error when the file cannot be created.
    CsvRecorder(const std::filesystem::path& file, const std::vector<std::string>& columnNames);
    ~CsvRecorder();
    CsvRecorder(const CsvRecorder&) = delete;
    CsvRecorder& operator=(const CsvRecorder&) = delete;

    // values.size() must equal the number of columns after time. Throws on a write error.
    void writeRow(double time, std::span<const double> values);
    void flush();
    std::size_t columns() const { return columns_; }
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
    std::size_t columns_;
    CrashSafeFile file_;
};

}  // namespace avcosim::master
