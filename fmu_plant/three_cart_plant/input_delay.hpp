// Transport delay on a piecewise-constant input: the value applied over a step starting at t is
// the input that was held at t - delay. Samples are kept with their times in a ring buffer sized
// once, so steps of any (also varying) length work without allocation.
#pragma once

#include <cstddef>
#include <vector>

namespace avcosim::plant {

class InputDelay {
public:
    // delay >= 0 s; capacity: how many past steps the buffer can span (delay / h must stay below it).
    // Throws std::invalid_argument for a negative or non-finite delay or a zero capacity with a delay.
    InputDelay(double delay, std::size_t capacity);

    // Records u as held from t on, and returns the value to apply from t: the latest sample taken
    // at or before t - delay (0 before the first one is that old: the actuator starts at rest).
    // Times within 1e-9 (1 + |t|) s count as equal, so t = n h grids land on their samples.
    // Throws std::length_error when the buffer cannot span the delay (step too short for capacity).
    double apply(double t, double u);

    // The buffer's samples, oldest first, as (time, value) pairs, for saving and restoring.
    std::vector<double> samples() const;
    void restore(const std::vector<double>& timeValuePairs);

private:
    struct Sample {
        double time, value;
    };
    const Sample& at(std::size_t age) const { return ring_[(oldest_ + age) % ring_.size()]; }
    void dropOlderThan(double time);

    double delay_;
    std::vector<Sample> ring_;
    std::size_t oldest_ = 0;
    std::size_t count_ = 0;
};

}  // namespace avcosim::plant
