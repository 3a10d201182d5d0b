#include "master/recorder/csv_file_observer.hpp"

#include <vector>

namespace avcosim::master {

void CsvFileObserver::runStarting(std::span<const std::string> columns, std::int64_t) {
    recorder_.reset();
    recorder_.emplace(file_, std::vector<std::string>(columns.begin(), columns.end()));
}

void CsvFileObserver::runEnded() {
    if (recorder_) recorder_->flush();
}

}  // namespace avcosim::master
