#include "studies/adaptive/control_metrics.hpp"

#include "signal/metrics.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace avcosim::master::adaptive_study {

std::span<const double> inWindow(std::span<const double> x, const Window& w, double sampleRate) {
    const auto first = std::size_t(std::ceil(w.from * sampleRate - 1e-9));
    const auto last = std::min(x.size(), std::size_t(std::ceil(w.to * sampleRate - 1e-9)));
    if (first >= last) throw std::invalid_argument("window holds no samples of the record");
    return x.subspan(first, last - first);
}

ControlScores scoreRun(std::span<const double> am2, std::span<const double> u, const Window& open,
                       const Window& closed, double enableTime, double sampleRate) {
    ControlScores s;
    s.residualVarOpen = signal::variance(inWindow(am2, open, sampleRate));
    s.residualVarClosed = signal::variance(inWindow(am2, closed, sampleRate));
    s.attenuationDb = signal::attenuationDb(s.residualVarOpen, s.residualVarClosed);
    s.controlRms = signal::rms(inWindow(u, closed, sampleRate));

    const double block = 0.25;
    const double limit = s.residualVarClosed * std::pow(10.0, 0.3);
    for (double t = enableTime; t + block <= closed.to + 1e-9; t += block) {
        const double v = signal::variance(inWindow(am2, {t, t + block}, sampleRate));
        if (v > limit) s.timeTo3dB = -1.0;
        else if (s.timeTo3dB < 0.0) s.timeTo3dB = t - enableTime;
    }
    return s;
}

std::vector<double> firFiltered(std::span<const double> h, std::span<const double> x) {
    std::vector<double> y(x.size(), 0.0);
    for (std::size_t n = 0; n < x.size(); ++n) {
        const std::size_t taps = std::min(h.size(), n + 1);
        double sum = 0.0;
        for (std::size_t k = 0; k < taps; ++k) sum += h[k] * x[n - k];
        y[n] = sum;
    }
    return y;
}

double bestFixedFilterDb(std::span<const double> target, std::span<const double> filtered, std::size_t length,
                         double noiseVar) {
    if (target.size() != filtered.size() || target.size() <= 2 * length)
        throw std::invalid_argument("bestFixedFilterDb: target and reference must have the same length, > 2 taps");
    const std::size_t n = target.size();
    // Autocorrelation of the filtered reference and its cross-correlation with the target.
    const auto m = static_cast<Eigen::Index>(length);
    Eigen::VectorXd r(m), p(m);
    for (std::size_t k = 0; k < length; ++k) {
        double rk = 0.0, pk = 0.0;
        for (std::size_t i = k; i < n; ++i) {
            rk += filtered[i] * filtered[i - k];
            pk += target[i] * filtered[i - k];
        }
        r(static_cast<Eigen::Index>(k)) = rk;
        p(static_cast<Eigen::Index>(k)) = pk;
    }
    Eigen::MatrixXd R(m, m);
    for (Eigen::Index i = 0; i < R.rows(); ++i)
        for (Eigen::Index j = 0; j < R.cols(); ++j) R(i, j) = r(std::abs(i - j));
    R.diagonal().array() += 1e-9 * r(0);
    const Eigen::VectorXd w = -R.ldlt().solve(p);

    std::vector<double> weights(w.data(), w.data() + w.size());
    const std::vector<double> cancel = firFiltered(weights, filtered);
    std::vector<double> residual(n);
    for (std::size_t i = 0; i < n; ++i) residual[i] = target[i] + cancel[i];
    // Skip the filter's start-up, where the window has not filled its taps yet.
    return signal::attenuationDb(signal::variance(target.subspan(length)) + noiseVar,
                                 signal::variance(std::span<const double>(residual).subspan(length)) + noiseVar);
}

}  // namespace avcosim::master::adaptive_study
