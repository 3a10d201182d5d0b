// The CSV recorder as an observer of a run: the file is created with the run's columns when the
// run starts (header "time,<columns>"), takes one row per communication point and is flushed
// when the run ends, so that a failed run keeps every row recorded before the failure.
#pragma once

#include "master/recorder/csv_recorder.hpp"
#include "master/stepping/observer.hpp"

#include <filesystem>
#include <optional>

namespace avcosim::master {

class CsvFileObserver final : public Observer {
public:
    explicit CsvFileObserver(std::filesystem::path file) : file_(std::move(file)) {}

    // Throws std::runtime_error when the file cannot be created.
    void runStarting(std::span<const std::string> columns, std::int64_t points) override;
    // Throws std::runtime_error on a write error.
    void pointObserved(double time, std::span<const double> values) override { recorder_->writeRow(time, values); }
    void runEnded() override;

private:
    std::filesystem::path file_;
    std::optional<CsvRecorder> recorder_;
};

}  // namespace avcosim::master
