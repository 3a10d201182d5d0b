// A serialised FMU state is bytes from outside. Damaged one byte at a time over its first hundred
// bytes (the layer's header: size, GUID, state codes, times), then by random mutations anywhere,
// each state is deserialised, set and stepped (FMI 2.0 and 3.0 alike): every call returns OK or
// Error (a step may also be discarded), the unit never crashes or hangs, and a good state brings
// the instance back to the very run it saved.
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <random>
#include <thread>

#include "tests/conformance/conformance_fixture.hpp"

namespace avcosim::conformance {
namespace {

// Ends the process with a message when one attempt takes longer than its budget: a hang in the
// unit cannot be interrupted, only reported.
class Watchdog {
public:
    explicit Watchdog(std::chrono::seconds budget) : budget_(budget), thread_([this] { watch(); }) {}
    ~Watchdog() {
        {
            std::lock_guard lock(mutex_);
            done_ = true;
        }
        wake_.notify_one();
        thread_.join();
    }
    void arm(std::string what) {
        std::lock_guard lock(mutex_);
        what_ = std::move(what);
        deadline_ = std::chrono::steady_clock::now() + budget_;
        ++attempt_;
        wake_.notify_one();
    }

private:
    void watch() {
        std::unique_lock lock(mutex_);
        while (!done_) {
            const auto seen = attempt_;
            if (wake_.wait_until(lock, deadline_, [&] { return done_ || attempt_ != seen; })) continue;
            std::fprintf(stderr, "state corruption: no answer within %lld s to %s\n",
                         static_cast<long long>(budget_.count()), what_.c_str());
            std::_Exit(EXIT_FAILURE);
        }
    }
    std::chrono::seconds budget_;
    std::mutex mutex_;
    std::condition_variable wake_;
    std::string what_ = "the set-up";
    std::chrono::steady_clock::time_point deadline_ = std::chrono::steady_clock::now() + std::chrono::hours(1);
    unsigned long attempt_ = 0;
    bool done_ = false;
    std::thread thread_;
};

struct Tally {
    int refusedAtDeserialise = 0, refusedAtSet = 0, refusedAtStep = 0, ran = 0;
};

// Deserialise, set, step from t and read every Float64 output; the status of each call must be
// one the standard allows for bad input, and the instance must still save its state.
void attempt(TestedInstance& instance, const TestedDescription& md, const std::vector<char>& bytes, double t,
             double h, Tally& tally, const std::string& what) {
    void* state = nullptr;
    Status status = instance.deserializeState(bytes.data(), bytes.size(), &state);
    if (status != Status::ok) {
        EXPECT_EQ(status, Status::error) << what;
        EXPECT_EQ(state, nullptr) << what;
        ++tally.refusedAtDeserialise;
        return;
    }
    status = instance.setState(state);
    EXPECT_EQ(instance.freeState(&state), Status::ok) << what;
    if (status != Status::ok) {
        EXPECT_EQ(status, Status::error) << what;
        ++tally.refusedAtSet;
    } else {
        status = instance.doStep(t, h);
        EXPECT_TRUE(status == Status::ok || status == Status::error || status == Status::discard)
            << what << ": " << toString(status);
        if (status == Status::ok) {
            for (const TestedVariable& v : md.variables) {
                if (v.kind != Kind::Float64 || v.causality != "output") continue;
                double value = 0;
                EXPECT_EQ(instance.getFloat64(&v.valueReference, 1, &value), Status::ok) << what << ", " << v.name;
            }
            ++tally.ran;
        } else {
            ++tally.refusedAtStep;
        }
    }
    void* after = nullptr;
    EXPECT_EQ(instance.getState(&after), Status::ok) << what << ": the instance cannot save its state";
    instance.freeState(&after);
}

std::vector<char> serialized(TestedInstance& instance) {
    void* saved = nullptr;
    require(instance.getState(&saved), "getting the FMU state", instance);
    std::size_t size = 0;
    require(instance.serializedStateSize(saved, &size), "the serialized state's size", instance);
    std::vector<char> bytes(size);
    require(instance.serializeState(saved, bytes.data(), bytes.size()), "serializing the state", instance);
    instance.freeState(&saved);
    return bytes;
}

TEST_F(Conformance, DamagedSerializedStatesAreRefusedOrHarmless) {
    if (!md().canSerializeFMUState) GTEST_SKIP() << "canSerializeFMUState is false";
    auto source = make("corruption-source");
    initialize(*source);
    run(*source, 0, 5);
    const std::vector<char> bytes = serialized(*source);
    const double t = startTime() + 5 * stepSize();
    const Trajectory original = run(*source, 5, 5);

    auto target = make("corruption-target");
    initialize(*target);
    void* good = nullptr;
    ASSERT_EQ(target->deserializeState(bytes.data(), bytes.size(), &good), Status::ok);
    Watchdog watchdog(std::chrono::seconds(20));
    Tally tally;
    const auto restoreGood = [&](const std::string& what) {
        ASSERT_EQ(target->setState(good), Status::ok) << "the good state after " << what;
    };

    const std::size_t headerBytes = std::min<std::size_t>(100, bytes.size());
    for (std::size_t i = 0; i < headerBytes; ++i) {
        for (const unsigned mask : {0x01u, 0x10u, 0x80u, 0xffu}) {
            std::vector<char> damaged = bytes;
            damaged[i] = static_cast<char>(static_cast<unsigned char>(damaged[i]) ^ mask);
            const std::string what = "byte " + std::to_string(i) + " xor " + std::to_string(mask);
            watchdog.arm(what);
            attempt(*target, md(), damaged, t, stepSize(), tally, what);
            restoreGood(what);
        }
    }
    constexpr int mutations = 400;
    std::mt19937 random(20240613);
    for (int n = 0; n < mutations; ++n) {
        std::vector<char> damaged = bytes;
        std::string what = "mutation " + std::to_string(n) + ":";
        for (unsigned k = 0, count = 1 + random() % 4; k < count; ++k) {
            const std::size_t at = random() % damaged.size();
            damaged[at] = static_cast<char>(random() % 256);
            what += " byte " + std::to_string(at);
        }
        watchdog.arm(what);
        attempt(*target, md(), damaged, t, stepSize(), tally, what);
        restoreGood(what);
    }
    watchdog.arm("the good state's run");
    EXPECT_TRUE(bitIdentical(original, run(*target, 5, 5))) << "the good state no longer reproduces the run";
    target->freeState(&good);
    RecordProperty("refusedAtDeserialise", tally.refusedAtDeserialise);
    RecordProperty("refusedAtSet", tally.refusedAtSet);
    RecordProperty("refusedAtStep", tally.refusedAtStep);
    RecordProperty("ran", tally.ran);
    std::printf("%zu-byte state, %d damaged states: %d refused at deserialisation, %d at setting, %d at the step, "
                "%d ran\n",
                bytes.size(), mutations + 4 * int(headerBytes), tally.refusedAtDeserialise, tally.refusedAtSet,
                tally.refusedAtStep, tally.ran);
}

}  // namespace
}  // namespace avcosim::conformance
