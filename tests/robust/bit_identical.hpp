// For tests that results do not depend on the number of threads: bit-for-bit comparisons and a
// thread count set for one scope.
#pragma once

#include "core/lti/state_space.hpp"
#include "core/robust/parallel_for.hpp"

#include <Eigen/Dense>

#include <cstddef>
#include <cstring>

namespace avcosim::robust::testing {

// Byte for byte (== would take -0 for 0 and refuse NaN for NaN).
template <typename Derived>
bool sameBits(const Eigen::DenseBase<Derived>& a, const Eigen::DenseBase<Derived>& b) {
    using Scalar = typename Derived::Scalar;
    const auto& x = a.derived().eval();
    const auto& y = b.derived().eval();
    return x.rows() == y.rows() && x.cols() == y.cols() &&
           std::memcmp(x.data(), y.data(), sizeof(Scalar) * static_cast<std::size_t>(x.size())) == 0;
}

inline bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

inline bool sameBits(const lti::StateSpace& a, const lti::StateSpace& b) {
    return sameBits(a.A, b.A) && sameBits(a.B, b.B) && sameBits(a.C, b.C) && sameBits(a.D, b.D);
}

// parallelFor's thread count for the lifetime of this object, then the default again.
class ThreadCount {
public:
    explicit ThreadCount(std::size_t threads) { setParallelThreads(threads); }
    ~ThreadCount() { setParallelThreads(0); }
    ThreadCount(const ThreadCount&) = delete;
    ThreadCount& operator=(const ThreadCount&) = delete;
};

}  // namespace avcosim::robust::testing
