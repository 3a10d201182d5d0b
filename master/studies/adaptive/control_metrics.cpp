#include "master/studies/adaptive/control_metrics.hpp"

#include "core/signal/metrics.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

namespace avcosim::master::adaptive_study {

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

double bestFixedFilterDb(std::span<const double> target, std::span<const double> filtered, std::size_t from,
                         std::size_t to, std::span<const double> secondary, std::size_t length, double noiseVar) {
    if (target.size() != filtered.size() || to > target.size() || from < length || to <= from + length)
        throw std::invalid_argument("bestFixedFilterDb: target and reference must have the same length, and the "
                                    "window [from, to) hold more than `length` samples after `length` of history");
    const auto m = static_cast<Eigen::Index>(length);
    const double n = double(to - from);
    // R(i, j) = mean over the window of f(k - i) f(k - j), p(j) = mean of t(k) f(k - j).
    Eigen::MatrixXd R(m, m);
    Eigen::VectorXd p(m);
    for (std::size_t j = 0; j < length; ++j) {
        double r0j = 0.0, pj = 0.0;
        for (std::size_t k = from; k < to; ++k) {
            r0j += filtered[k] * filtered[k - j];
            pj += target[k] * filtered[k - j];
        }
        R(0, Eigen::Index(j)) = r0j / n;
        p(Eigen::Index(j)) = pj / n;
    }
    // Shifting both lags by one moves the window back one sample: one term enters, one leaves.
    for (std::size_t i = 0; i + 1 < length; ++i)
        for (std::size_t j = i; j + 1 < length; ++j)
            R(Eigen::Index(i + 1), Eigen::Index(j + 1)) =
                R(Eigen::Index(i), Eigen::Index(j)) +
                (filtered[from - 1 - i] * filtered[from - 1 - j] - filtered[to - 1 - i] * filtered[to - 1 - j]) / n;
    for (std::size_t lag = 0; lag < length; ++lag) {
        double r = 0.0;
        for (std::size_t k = 0; k + lag < secondary.size(); ++k) r += secondary[k] * secondary[k + lag];
        for (std::size_t i = 0; i + lag < length; ++i) {
            R(Eigen::Index(i), Eigen::Index(i + lag)) += noiseVar * r;
        }
    }
    const Eigen::MatrixXd full = R.selfadjointView<Eigen::Upper>();
    const Eigen::VectorXd w = -full.ldlt().solve(p);
    // At the optimum R w = -p, so the mean square t^2 + 2 w.p + w'Rw is t^2 + w.p.
    double targetSquare = 0.0;
    for (std::size_t k = from; k < to; ++k) targetSquare += target[k] * target[k];
    targetSquare /= n;
    return signal::attenuationDb(targetSquare + noiseVar, std::max(targetSquare + w.dot(p), 0.0) + noiseVar);
}

std::vector<double> toneConvergenceTimes(std::span<const double> x, std::span<const double> frequenciesHz,
                                         double enableTime, const Window& closed, double sampleRate,
                                         double noiseStd) {
    const double block = 0.4;
    const auto amplitude = [&](double f, const Window& w) {
        const auto part = inWindow(x, w, sampleRate);
        const auto first = std::size_t(std::ceil(w.from * sampleRate - 1e-9));
        std::complex<double> sum = 0.0;
        for (std::size_t k = 0; k < part.size(); ++k)
            sum += part[k] * std::polar(1.0, -2.0 * std::numbers::pi * f * double(first + k) / sampleRate);
        return 2.0 * std::abs(sum) / double(part.size());
    };
    const double noiseFloor = 3.0 * 2.0 * noiseStd / std::sqrt(block * sampleRate);
    std::vector<double> times;
    for (const double f : frequenciesHz) {
        const double limit = std::max(amplitude(f, closed) * std::pow(10.0, 3.0 / 20.0), noiseFloor);
        double time = -1.0;
        for (double t = enableTime; t + block <= closed.to + 1e-9; t += block) {
            if (amplitude(f, {t, t + block}) > limit) time = -1.0;
            else if (time < 0.0) time = t - enableTime;
        }
        times.push_back(time);
    }
    return times;
}

}  // namespace avcosim::master::adaptive_study
