#include "master/cli/unit_fault_report.hpp"

#include "master/recorder/crash_safe_file.hpp"

#include <algorithm>
#include <charconv>
#include <csignal>
#include <cstring>
#include <stdexcept>
#include <string>
#include <unistd.h>

namespace avcosim::cli {

namespace {

// A line built without allocating or locking: what a signal handler may do. std::to_chars is
// plain computation on the caller's buffer.
class Line {
public:
    Line& operator<<(const char* text) {
        if (text == nullptr) text = "?";
        const std::size_t n = std::min(std::strlen(text), sizeof text_ - 1 - size_);
        std::memcpy(text_ + size_, text, n);
        size_ += n;
        return *this;
    }
    // Fixed with six decimals, as std::to_string writes the times of the other error messages.
    Line& fixed(double value) {
        const auto r = std::to_chars(text_ + size_, text_ + sizeof text_ - 1, value, std::chars_format::fixed, 6);
        if (r.ec == std::errc{}) size_ = static_cast<std::size_t>(r.ptr - text_);
        return *this;
    }
    void writeToStderr() {
        text_[size_++] = '\n';
        for (std::size_t done = 0; done < size_;) {
            const ssize_t n = ::write(STDERR_FILENO, text_ + done, size_ - done);
            if (n <= 0) return;
            done += static_cast<std::size_t>(n);
        }
    }

private:
    char text_[1024];
    std::size_t size_ = 0;
};

// "instance 'NAME' (MODEL): FUNCTION"
void describe(Line& line, const importer::UnitCall& call) {
    line << "instance '" << call.instance << "' (" << call.model << "): " << call.function;
}

const char* signalName(int signal) {
    switch (signal) {
    case SIGSEGV: return "SIGSEGV";
    case SIGBUS: return "SIGBUS";
    case SIGFPE: return "SIGFPE";
    case SIGILL: return "SIGILL";
    case SIGABRT: return "SIGABRT";
    }
    return "a signal";
}

constexpr int kCrashSignals[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};
constexpr const char* kRowsSaved = "; every row recorded before it is saved in the CSV";

void reportCrash(int signal) {
    Line line;
    line << "avcosim: error: ";
    importer::UnitCall call;
    if (importer::callOfThisThread(&call)) {
        describe(line, call);
        line << " crashed (" << signalName(signal) << ") at t=";
        line.fixed(call.time) << kRowsSaved;
    } else {
        line << "crashed (" << signalName(signal) << ") outside any unit call, a fault of avcosim itself" << kRowsSaved;
    }
    line.writeToStderr();
    master::CrashSafeFile::saveAllCommitted();
    // SA_RESETHAND gave the signal its default action back: raised again, it ends the process
    // as the crash would have.
    std::raise(signal);
}

}  // namespace

void installCrashReport() {
    static char alternateStack[1 << 16];
    stack_t stack{};
    stack.ss_sp = alternateStack;
    stack.ss_size = sizeof alternateStack;
    if (sigaltstack(&stack, nullptr) != 0) throw std::runtime_error("cannot install the crash report's stack");
    struct sigaction action {};
    action.sa_handler = reportCrash;
    action.sa_flags = SA_ONSTACK | SA_RESETHAND;
    sigemptyset(&action.sa_mask);
    for (const int signal : kCrashSignals)
        if (sigaction(signal, &action, nullptr) != 0)
            throw std::runtime_error("cannot install the crash report for " + std::string(signalName(signal)));
}

std::unique_ptr<importer::HangWatchdog> startHangWatchdog(double seconds) {
    if (!(seconds > 0.0)) throw std::invalid_argument("--timeout must be positive, got " + std::to_string(seconds));
    // Beyond a year the limit means "no limit" anyway; capped so that the milliseconds fit.
    const double capped = std::min(seconds, 3.2e7);
    const auto limit = std::chrono::milliseconds(static_cast<long long>(capped * 1000.0 + 0.5));
    return std::make_unique<importer::HangWatchdog>(
        std::max(limit, std::chrono::milliseconds(1)), [seconds](const importer::UnitCall& call) {
            Line line;
            line << "avcosim: error: ";
            describe(line, call);
            line << " did not return within ";
            char limitText[32];
            const auto end = std::to_chars(limitText, limitText + sizeof limitText - 1, seconds).ptr;
            *end = '\0';
            line << limitText << " s (--timeout) at t=";
            line.fixed(call.time) << kRowsSaved;
            line.writeToStderr();
            master::CrashSafeFile::saveAllCommitted();
            ::_exit(1);
        });
}

}  // namespace avcosim::cli
