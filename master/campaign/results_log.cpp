#include "master/campaign/results_log.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

namespace avcosim::campaign {

namespace {

std::vector<std::filesystem::path> resultsFiles(const std::filesystem::path& folder) {
    std::vector<std::filesystem::path> files;
    if (!std::filesystem::is_directory(folder)) return files;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        const std::string name = entry.path().filename().string();
        if (entry.is_regular_file() && name.starts_with("cases-") && name.ends_with(".jsonl"))
            files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

std::runtime_error fileError(const char* what, const std::filesystem::path& file) {
    return std::runtime_error(std::string("cannot ") + what + " " + file.string() + ": " + std::strerror(errno));
}

// True when the file is not empty and its last byte is not a line break.
bool endsWithPartialLine(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary | std::ios::ate);
    if (!in || in.tellg() <= 0) return false;
    in.seekg(-1, std::ios::end);
    return in.get() != '\n';
}

}  // namespace

ResultsLog::ResultsLog(const std::filesystem::path& folder, int rank)
    : file_(folder / ("cases-" + std::to_string(rank) + ".jsonl")) {
    const bool partial = endsWithPartialLine(file_);
    fd_ = ::open(file_.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw fileError("open", file_);
    if (partial) write("\n");
}

ResultsLog::~ResultsLog() {
    if (fd_ >= 0) ::close(fd_);
}

void ResultsLog::write(const std::string& text) {
    std::size_t done = 0;
    while (done < text.size()) {
        const ssize_t n = ::write(fd_, text.data() + done, text.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) throw fileError("append to", file_);
        done += static_cast<std::size_t>(n);
    }
    if (::fdatasync(fd_) != 0) throw fileError("flush", file_);
}

void ResultsLog::append(const CaseResult& result) { write(toJson(result, true).dump() + "\n"); }

FinishedCases readFinishedCases(const std::filesystem::path& folder, std::size_t caseCount) {
    FinishedCases finished;
    for (const auto& file : resultsFiles(folder)) {
        std::ifstream in(file);
        std::string line;
        while (std::getline(in, line)) {
            if (line.empty()) continue;
            try {
                CaseResult r = caseResultFromJson(nlohmann::json::parse(line));
                if (r.index < caseCount) {
                    finished.byIndex.try_emplace(r.index, std::move(r));
                    continue;
                }
            } catch (const std::exception&) {
                // A line cut short by a kill, or not a case: that case runs again.
            }
            ++finished.skippedLines;
        }
    }
    return finished;
}

bool hasResultsFiles(const std::filesystem::path& folder) { return !resultsFiles(folder).empty(); }

}  // namespace avcosim::campaign
