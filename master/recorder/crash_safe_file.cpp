#include "master/recorder/crash_safe_file.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <string>
#include <unistd.h>

namespace avcosim::master {

namespace {

// The files a crash handler saves. A fixed table of atomics, so that the handler neither locks
// nor allocates; a file beyond its size is still written normally, only not saved on a crash.
constexpr std::size_t kMaxOpenFiles = 256;
std::array<std::atomic<CrashSafeFile*>, kMaxOpenFiles> openFiles{};

// The buffer holds several records, so that a run of short rows costs one write() per buffer.
constexpr std::size_t kBufferRecords = 8;
constexpr std::size_t kMinBufferBytes = 1 << 16;

// write(2) of every byte, retried on EINTR and short writes. Async-signal-safe.
bool writeAll(int fd, const char* bytes, std::size_t n) noexcept {
    while (n > 0) {
        const ssize_t written = ::write(fd, bytes, n);
        if (written < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        bytes += written;
        n -= static_cast<std::size_t>(written);
    }
    return true;
}

}  // namespace

CrashSafeFile::CrashSafeFile(const std::filesystem::path& file, std::size_t recordCapacity)
    : path_(file),
      capacity_(std::max(kMinBufferBytes, kBufferRecords * recordCapacity)),
      buffer_(new char[capacity_]),
      recordCapacity_(recordCapacity) {
    fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd_ < 0) throw std::runtime_error("cannot create output file " + file.string() + ": " + std::strerror(errno));
    for (auto& slot : openFiles) {
        CrashSafeFile* expected = nullptr;
        if (slot.compare_exchange_strong(expected, this)) break;
    }
}

CrashSafeFile::~CrashSafeFile() {
    for (auto& slot : openFiles) {
        CrashSafeFile* expected = this;
        if (slot.compare_exchange_strong(expected, nullptr)) break;
    }
    writeAll(fd_, buffer_.get(), committed_.load());
    ::close(fd_);
}

char* CrashSafeFile::reserve(std::size_t n) {
    const std::size_t recordSoFar = used_ - committed_.load(std::memory_order_relaxed);
    if (recordSoFar + n > recordCapacity_)
        throw std::logic_error(path_.string() + ": a record of more than " + std::to_string(recordCapacity_) +
                               " bytes");
    return buffer_.get() + used_;
}

void CrashSafeFile::append(std::string_view text) {
    std::memcpy(reserve(text.size()), text.data(), text.size());
    advance(text.size());
}

void CrashSafeFile::commit() {
    committed_.store(used_, std::memory_order_release);
    if (capacity_ - used_ < recordCapacity_) writeCommitted();
}

void CrashSafeFile::flush() { writeCommitted(); }

void CrashSafeFile::writeCommitted() {
    const std::size_t committed = committed_.load(std::memory_order_relaxed);
    if (!writeAll(fd_, buffer_.get(), committed))
        throw std::runtime_error("cannot write to " + path_.string() + ": " + std::strerror(errno));
    // The record in progress, if any, moves to the front.
    committed_.store(0, std::memory_order_release);
    std::memmove(buffer_.get(), buffer_.get() + committed, used_ - committed);
    used_ -= committed;
}

void CrashSafeFile::saveAllCommitted() noexcept {
    for (auto& slot : openFiles) {
        const CrashSafeFile* file = slot.load();
        if (file == nullptr) continue;
        writeAll(file->fd_, file->buffer_.get(), file->committed_.load(std::memory_order_acquire));
    }
}

}  // namespace avcosim::master
