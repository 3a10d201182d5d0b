#include "master/importer/unit_call.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace avcosim::importer {

namespace {

// One thread's record. `calls` counts beginnings and ends of calls, so it is odd during a call:
// a watchdog that sees the same odd count twice, limit apart, has seen one call last that long.
struct Slot {
    std::atomic<bool> claimed{false};
    std::atomic<std::uint64_t> calls{0};
    std::atomic<const char*> instance{nullptr}, model{nullptr}, function{nullptr};
    std::atomic<double> time{0.0};
};

std::array<Slot, UnitCallScope::kMaxThreads> slots;

// Plain pointer: reading it needs no initialisation, so the crash handler may.
thread_local Slot* threadSlot = nullptr;

// Gives the thread's slot back when the thread ends.
struct SlotRelease {
    ~SlotRelease() {
        if (threadSlot != nullptr) threadSlot->claimed.store(false, std::memory_order_release);
    }
};
thread_local SlotRelease slotRelease;

Slot* claimSlot() {
    for (Slot& slot : slots) {
        bool expected = false;
        if (slot.claimed.compare_exchange_strong(expected, true, std::memory_order_acq_rel)) {
            (void)&slotRelease;  // constructs it, so that its destructor runs at thread exit
            return &slot;
        }
    }
    return nullptr;
}

// Only the slot's own thread writes it, so a load and a store do what fetch_add would, without
// the locked read-modify-write that costs as much as a small unit call, twice per call.
void countCall(Slot& slot) noexcept {
    slot.calls.store(slot.calls.load(std::memory_order_relaxed) + 1, std::memory_order_release);
}

UnitCall read(const Slot& slot) {
    return {slot.instance.load(std::memory_order_relaxed), slot.model.load(std::memory_order_relaxed),
            slot.function.load(std::memory_order_relaxed), slot.time.load(std::memory_order_relaxed)};
}

}  // namespace

UnitCallScope::UnitCallScope(const char* instance, const char* model, const char* function, double time) noexcept {
    if (threadSlot == nullptr) threadSlot = claimSlot();
    Slot* slot = threadSlot;
    if (slot == nullptr) return;
    slot->instance.store(instance, std::memory_order_relaxed);
    slot->model.store(model, std::memory_order_relaxed);
    slot->function.store(function, std::memory_order_relaxed);
    slot->time.store(time, std::memory_order_relaxed);
    countCall(*slot);
}

UnitCallScope::~UnitCallScope() {
    if (threadSlot != nullptr) countCall(*threadSlot);
}

bool callOfThisThread(UnitCall* call) noexcept {
    const Slot* slot = threadSlot;
    if (slot == nullptr || slot->calls.load(std::memory_order_acquire) % 2 == 0) return false;
    *call = read(*slot);
    return true;
}

struct HangWatchdog::Thread {
    std::mutex mutex;
    std::condition_variable wake;
    bool stop = false;
    std::thread worker;
};

HangWatchdog::HangWatchdog(std::chrono::milliseconds limit, std::function<void(const UnitCall&)> onHang)
    : thread_(std::make_unique<Thread>()) {
    if (limit.count() <= 0) throw std::invalid_argument("the call time limit must be positive");
    const auto period = std::clamp(limit / 8, std::chrono::milliseconds(10), std::chrono::milliseconds(250));
    thread_->worker = std::thread([this, limit, period, onHang = std::move(onHang)] {
        using Clock = std::chrono::steady_clock;
        struct Seen {
            std::uint64_t calls = 0;
            Clock::time_point since{};
        };
        std::array<Seen, UnitCallScope::kMaxThreads> seen{};
        std::unique_lock lock(thread_->mutex);
        while (!thread_->wake.wait_for(lock, period, [this] { return thread_->stop; })) {
            const auto now = Clock::now();
            for (std::size_t i = 0; i < slots.size(); ++i) {
                const std::uint64_t calls = slots[i].calls.load(std::memory_order_acquire);
                if (calls % 2 == 0 || calls != seen[i].calls) {
                    seen[i] = {calls, now};
                } else if (now - seen[i].since >= limit) {
                    lock.unlock();
                    onHang(read(slots[i]));
                    return;
                }
            }
        }
    });
}

HangWatchdog::~HangWatchdog() {
    {
        std::lock_guard lock(thread_->mutex);
        thread_->stop = true;
    }
    thread_->wake.notify_all();
    thread_->worker.join();
}

}  // namespace avcosim::importer
