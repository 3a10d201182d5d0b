#include "core/lti/transfer_function.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace avcosim::lti {
namespace {

void dropLeadingZeros(std::vector<double>& c) {
    const auto first = std::find_if(c.begin(), c.end(), [](double v) { return v != 0.0; });
    c.erase(c.begin(), first);
}

std::string describe(const std::vector<double>& c) {
    std::string s = "[";
    for (std::size_t i = 0; i < c.size(); ++i) {
        if (i > 0) s += ' ';
        s += std::to_string(c[i]);
    }
    return s + "]";
}

}  // namespace

StateSpace tf(std::vector<double> num, std::vector<double> den, std::string input, std::string output,
              double sampleTime) {
    const std::string what = "tf(" + describe(num) + ", " + describe(den) + "): ";
    for (const auto* c : {&num, &den})
        if (!std::all_of(c->begin(), c->end(), [](double v) { return std::isfinite(v); }))
            throw std::invalid_argument(what + "coefficients must be finite");
    dropLeadingZeros(num);
    dropLeadingZeros(den);
    if (den.empty()) throw std::invalid_argument(what + "the denominator is zero");
    if (num.size() > den.size()) throw std::invalid_argument(what + "improper: numerator degree exceeds denominator's");
    if (!(sampleTime >= 0.0)) throw std::invalid_argument(what + "sample time must be 0 or positive");
    const auto n = static_cast<Eigen::Index>(den.size()) - 1;
    // Monic denominator s^n + a1 s^(n-1) + ... + an; numerator padded to the same length.
    const double lead = den[0];
    std::vector<double> b(den.size() - num.size(), 0.0);
    b.insert(b.end(), num.begin(), num.end());
    for (auto& v : b) v /= lead;
    for (auto& v : den) v /= lead;

    StateSpace sys;
    sys.sampleTime = sampleTime;
    sys.A = Eigen::MatrixXd::Zero(n, n);
    sys.B = Eigen::MatrixXd::Zero(n, 1);
    sys.C.resize(1, n);
    sys.D.resize(1, 1);
    sys.D(0, 0) = b[0];
    if (n > 0) sys.B(0, 0) = 1.0;
    for (Eigen::Index i = 0; i < n; ++i) {
        const auto k = static_cast<std::size_t>(i + 1);
        sys.A(0, i) = -den[k];
        if (i > 0) sys.A(i, i - 1) = 1.0;
        sys.C(0, i) = b[k] - b[0] * den[k];
    }
    if (!input.empty()) sys.inputs = {std::move(input)};
    if (!output.empty()) sys.outputs = {std::move(output)};
    return sys;
}

}  // namespace avcosim::lti
