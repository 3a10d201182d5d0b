#include "master/stepping/algorithm.hpp"

#include <stdexcept>

namespace avcosim::master {

Algorithm parseAlgorithm(std::string_view text) {
    if (text == "jacobi") return Algorithm::Jacobi;
    if (text == "gauss-seidel") return Algorithm::GaussSeidel;
    throw std::invalid_argument("unknown algorithm '" + std::string(text) +
                                "' (expected jacobi or gauss-seidel)");
}

std::string algorithmName(Algorithm algorithm) {
    return algorithm == Algorithm::Jacobi ? "jacobi" : "gauss-seidel";
}

}  // namespace avcosim::master
