#include "core/robust_problem/first_order_weight.hpp"

#include "core/lti/transfer_function.hpp"

#include <cmath>
#include <stdexcept>

namespace avcosim::robust_problem {

double firstOrderWeightPole(double dc, double crossover, double hf) {
    const bool rising = dc >= 0.0 && dc < 1.0 && hf > 1.0;
    const bool falling = hf >= 0.0 && hf < 1.0 && dc > 1.0;
    if (!(crossover > 0.0) || !std::isfinite(crossover) || !std::isfinite(hf) || !(rising || falling))
        throw std::invalid_argument("first-order weight: need 0 <= dc < 1 < hf or 0 <= hf < 1 < dc and crossover > 0; got dc = " +
                                    std::to_string(dc) + ", crossover = " + std::to_string(crossover) +
                                    ", hf = " + std::to_string(hf));
    return crossover * std::sqrt((hf * hf - 1.0) / (1.0 - dc * dc));
}

lti::StateSpace firstOrderWeight(double dc, double crossover, double hf, std::string input, std::string output) {
    const double c = firstOrderWeightPole(dc, crossover, hf);
    return lti::tf({hf, dc * c}, {1.0, c}, std::move(input), std::move(output));
}

}  // namespace avcosim::robust_problem
