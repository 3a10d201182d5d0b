// An output file whose records survive the process dying in the middle of a run. Bytes appended
// wait in the file's own buffer; commit() marks them a whole record; records go to the file when
// the buffer fills, on flush() and on destruction. When a unit crashes or hangs, the process
// ends without unwinding, and saveAllCommitted() (async-signal-safe, for a crash handler or a
// watchdog) writes every open file's committed records, so that nothing recorded is lost; an
// appended record not yet committed is left out, never written in part.
#pragma once

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <string_view>

namespace avcosim::master {

class CrashSafeFile {
public:
    // Creates (truncates) the file, with a buffer for records of up to recordCapacity bytes.
    // Throws std::runtime_error naming the file when it cannot be created.
    CrashSafeFile(const std::filesystem::path& file, std::size_t recordCapacity);
    ~CrashSafeFile();  // writes what is committed; a write error here goes unreported (flush first)
    CrashSafeFile(const CrashSafeFile&) = delete;
    CrashSafeFile& operator=(const CrashSafeFile&) = delete;

    // Room for n more bytes of the current record: write them, then advance(n). Throws
    // std::logic_error when the record would exceed recordCapacity.
    char* reserve(std::size_t n);
    void advance(std::size_t n) { used_ += n; }
    void append(std::string_view text);
    // Ends the current record; writes the buffer out when less than a record's room is left.
    // Throws std::runtime_error naming the file on a write error.
    void commit();
    void flush();  // writes every committed record; throws as commit()

    // Writes the committed records of every CrashSafeFile alive. Async-signal-safe; meant for a
    // process that is about to end, from the thread that crashed or from a watchdog while the
    // recording thread is stuck in a unit call.
    static void saveAllCommitted() noexcept;

private:
    void writeCommitted();

    std::filesystem::path path_;
    int fd_ = -1;
    std::size_t capacity_;
    std::unique_ptr<char[]> buffer_;
    std::size_t used_ = 0;                 // bytes in the buffer, committed or not
    std::atomic<std::size_t> committed_{0};  // bytes in the buffer that form whole records
    std::size_t recordCapacity_;
};

}  // namespace avcosim::master
