// Communication points on an integer grid: t_n = t0 + n*h, the last step shortened so that the
// final point is exactly the stop time. Computing t_n from n (never by adding h repeatedly)
// keeps millions of steps free of drift.
#pragma once

#include <cstdint>

namespace avcosim::master {

class TimeGrid {
public:
    // Throws std::invalid_argument, with the values, unless h > 0 and stop > start (all finite),
    // the grid has at most 2^53 steps (so that every point is exact in its index) and h is more
    // than twice the spacing of doubles near the largest time (so that no two points coincide).
    TimeGrid(double startTime, double stopTime, double stepSize);

    std::int64_t steps() const { return steps_; }  // number of doStep calls
    double startTime() const { return start_; }
    double stopTime() const { return stop_; }
    double nominalStep() const { return step_; }
    // Communication point n, 0 <= n <= steps(); point steps() is the stop time exactly.
    double time(std::int64_t n) const;
    // Length of the step from point n to point n + 1: the nominal step, bit for bit, for every
    // step but a shortened last one. Not time(n + 1) - time(n): that differs from the nominal step
    // by rounding on most steps, and every unit that keeps its exact step map for one h (the
    // plant's zero-order hold, the LTI controller, the coloured noise) would recompute it at
    // most steps. time(n) + stepLength(n) then differs from time(n + 1) by rounding only, as the
    // FMI units accept.
    double stepLength(std::int64_t n) const { return n + 1 < steps_ ? step_ : lastStep_; }

private:
    double start_, stop_, step_;
    std::int64_t steps_;
    double lastStep_;  // step_ unless the run is not a whole number of steps
};

}  // namespace avcosim::master
