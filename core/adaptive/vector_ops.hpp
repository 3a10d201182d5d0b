// Vector kernels shared by the filters, on spans so that delay-line windows, std::vector and
// Eigen storage mix freely without copies.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace avcosim::adaptive {

inline Eigen::Map<const Eigen::VectorXd> asVector(std::span<const double> v) {
    return {v.data(), static_cast<Eigen::Index>(v.size())};
}
inline Eigen::Map<Eigen::VectorXd> asVector(std::span<double> v) {
    return {v.data(), static_cast<Eigen::Index>(v.size())};
}

// Sum of a[k] * b[k] over the shorter of the two.
inline double dot(std::span<const double> a, std::span<const double> b) {
    const std::size_t n = a.size() < b.size() ? a.size() : b.size();
    return asVector(a.first(n)).dot(asVector(b.first(n)));
}

// Replaces a filter's weights by saved ones; the count must match (std::invalid_argument).
inline void assignWeights(std::vector<double>& weights, std::span<const double> saved, const char* filterName) {
    if (saved.size() != weights.size())
        throw std::invalid_argument(std::string(filterName) + ": " + std::to_string(saved.size()) +
                                    " weights given, the filter has " + std::to_string(weights.size()));
    weights.assign(saved.begin(), saved.end());
}

}  // namespace avcosim::adaptive
