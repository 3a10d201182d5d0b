// A CSV file written by CsvRecorder (or any numeric CSV with a header row), read back by column.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace avcosim::master {

class CsvTable {
public:
    // Throws std::runtime_error naming the file and line for a missing file, a row of the
    // wrong length or a field that is not a number.
    static CsvTable read(const std::filesystem::path& file);

    const std::vector<std::string>& names() const { return names_; }
    std::size_t rows() const { return columns_.empty() ? 0 : columns_.front().size(); }
    // Throws std::runtime_error listing the file's columns when the name is not one of them.
    const std::vector<double>& column(const std::string& name) const;

private:
    std::filesystem::path file_;
    std::vector<std::string> names_;
    std::vector<std::vector<double>> columns_;
};

}  // namespace avcosim::master
