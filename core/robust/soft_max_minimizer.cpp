#include "core/robust/soft_max_minimizer.hpp"

#include <algorithm>
#include <cmath>

namespace avcosim::robust {

Objective softMaximum(const std::vector<double>& values, const std::vector<Eigen::VectorXd>& gradients, double tau) {
    Objective o;
    o.peak = *std::max_element(values.begin(), values.end());
    double sum = 0.0;
    for (double s : values) sum += std::exp((s - o.peak) / tau);
    o.value = o.peak + tau * std::log(sum);
    o.gradient = Eigen::VectorXd::Zero(gradients.front().size());
    for (std::size_t k = 0; k < values.size(); ++k) o.gradient += (std::exp((values[k] - o.peak) / tau) / sum) * gradients[k];
    return o;
}

Eigen::VectorXd minimizeByBfgs(const std::function<Objective(const Eigen::VectorXd&)>& objective, Eigen::VectorXd x,
                               int iterations) {
    Objective current = objective(x);
    Eigen::MatrixXd H = Eigen::MatrixXd::Identity(x.size(), x.size());
    for (int iteration = 0; iteration < iterations; ++iteration) {
        Eigen::VectorXd direction = -H * current.gradient;
        if (direction.dot(current.gradient) >= 0.0) {
            H.setIdentity();
            direction = -current.gradient;
        }
        double step = 1.0;
        Objective next;
        Eigen::VectorXd candidate;
        bool accepted = false;
        for (int halving = 0; halving < 30 && !accepted; ++halving, step *= 0.5) {
            candidate = x + step * direction;
            next = objective(candidate);
            accepted = next.value <= current.value + 1e-4 * step * direction.dot(current.gradient);
        }
        if (!accepted) break;
        const Eigen::VectorXd s = candidate - x, y = next.gradient - current.gradient;
        const double sy = s.dot(y);
        if (sy > 1e-12) {
            const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(x.size(), x.size());
            H = (I - s * y.transpose() / sy) * H * (I - y * s.transpose() / sy) + s * s.transpose() / sy;
        }
        const double improvement = current.value - next.value;
        x = candidate;
        current = next;
        if (improvement < 1e-9) break;
    }
    return x;
}

}  // namespace avcosim::robust
