// Which FMI call each thread of the master is making, so that a unit that crashes or never
// returns can be named: a crash handler reads the record of the thread that crashed
// (async-signal-safe), a HangWatchdog those of every thread. Recording a call costs a few atomic
// stores and allocates nothing, so every call of Instance is recorded, doStep included.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>

namespace avcosim::importer {

struct UnitCall {
    const char* instance = nullptr;  // instance name
    const char* model = nullptr;     // modelIdentifier
    const char* function = nullptr;  // "fmi2DoStep", ...
    double time = 0.0;               // the instance's simulation time when the call began
};

// Records one call for its lifetime: construct it just before the fmi2* call, in the same scope.
// The strings must outlive it. Up to kMaxThreads threads are recorded; calls of further threads
// are not (a report then says no call was in progress).
class UnitCallScope {
public:
    UnitCallScope(const char* instance, const char* model, const char* function, double time) noexcept;
    ~UnitCallScope();
    UnitCallScope(const UnitCallScope&) = delete;
    UnitCallScope& operator=(const UnitCallScope&) = delete;

    static constexpr int kMaxThreads = 64;
};

// The call the calling thread is in, if any: true and *call filled, else false.
// Async-signal-safe.
bool callOfThisThread(UnitCall* call) noexcept;

// A thread that watches the calls of every thread and calls onHang, on its own thread and at most
// once, with the first call found to have lasted longer than limit (found within limit plus an
// eighth of it, at most 250 ms later). onHang may end the process; if it returns, watching stops.
class HangWatchdog {
public:
    // Throws std::invalid_argument unless limit > 0.
    HangWatchdog(std::chrono::milliseconds limit, std::function<void(const UnitCall&)> onHang);
    ~HangWatchdog();  // stops the thread
    HangWatchdog(const HangWatchdog&) = delete;
    HangWatchdog& operator=(const HangWatchdog&) = delete;

private:
    struct Thread;
    std::unique_ptr<Thread> thread_;
};

}  // namespace avcosim::importer
