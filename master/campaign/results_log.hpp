// The campaign's results files: every finished case is appended as one JSON line (case_result.hpp,
// with its timing) to the file of the process that ran it, cases-<rank>.jsonl in the campaign
// folder, written with one write() and flushed to disk before the next case starts. A process
// killed at any point leaves every case it finished and at most one partial last line; reading
// skips such a line (and anything else that is not a whole case), so --resume runs that case again.
#pragma once

#include "master/campaign/case_result.hpp"

#include <cstddef>
#include <filesystem>
#include <map>

namespace avcosim::campaign {

class ResultsLog {
public:
    // Opens (creating) cases-<rank>.jsonl for appending; when an earlier run left a partial last
    // line, a line break ends it first so that the next case starts on a line of its own. Throws
    // std::runtime_error naming the file when it cannot be opened or written.
    ResultsLog(const std::filesystem::path& folder, int rank);
    ~ResultsLog();
    ResultsLog(const ResultsLog&) = delete;
    ResultsLog& operator=(const ResultsLog&) = delete;

    // Appends and flushes. Throws std::runtime_error naming the file on a write error.
    void append(const CaseResult& result);

private:
    void write(const std::string& text);
    std::filesystem::path file_;
    int fd_ = -1;
};

struct FinishedCases {
    std::map<std::size_t, CaseResult> byIndex;  // the first whole record of each case below caseCount
    std::size_t skippedLines = 0;               // partial, unreadable, or of a case beyond caseCount
};

// Every cases-*.jsonl in folder (none: nothing finished).
FinishedCases readFinishedCases(const std::filesystem::path& folder, std::size_t caseCount);

// True when folder holds a results file.
bool hasResultsFiles(const std::filesystem::path& folder);

}  // namespace avcosim::campaign
