#include "core/robust/peak_gain.hpp"

#include "core/robust/frequency_response.hpp"
#include "core/robust/slicot.hpp"
#include "core/robust/stability.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace avcosim::robust {

PeakGain hinfNorm(const lti::StateSpace& sys, double relativeTolerance) {
    requireContinuous(sys, "hinfNorm");
    const double abscissa = spectralAbscissa(sys.A);
    if (abscissa >= 0.0)
        throw std::invalid_argument("hinfNorm: the system is unstable (largest pole real part " +
                                    std::to_string(abscissa) + "), its H-infinity norm is infinite");
    return linfNorm(sys, relativeTolerance);
}

PeakGain linfNorm(const lti::StateSpace& sys, double relativeTolerance) {
    using namespace slicot;
    requireContinuous(sys, "linfNorm");
    if (!(relativeTolerance >= 0.0 && relativeTolerance < 1.0))
        throw std::invalid_argument("linfNorm: tolerance must be in [0, 1)");
    const Int n = static_cast<Int>(sys.states());
    const Int m = static_cast<Int>(sys.B.cols());
    const Int p = static_cast<Int>(sys.C.rows());
    Eigen::MatrixXd a = fortranCopy(sys.A), b = fortranCopy(sys.B), c = fortranCopy(sys.C),
                    d = fortranCopy(sys.D), e = fortranBuffer(1, 1);
    const Int lda = leading(n), ldb = leading(n), ldc = leading(p), ldd = leading(p), lde = 1;
    double fpeak[2] = {0.0, 1.0};  // no estimate of the peak frequency
    double gpeak[2] = {0.0, 0.0};
    // Upper bound of the minimal workspace given in the AB13DD documentation, doubled for speed.
    const Int minPM = std::min(p, m), maxPM = std::max(p, m);
    const Int ldwork = 2 * std::max<Int>(1, 15 * n * n + p * p + m * m + (6 * n + 3) * (p + m) +
                                                4 * p * m + n * m + 22 * n + 7 * minPM);
    const Int lcwork = 2 * std::max<Int>(1, (n + m) * (n + p) + 2 * minPM + maxPM);
    std::vector<Int> iwork(std::max<Int>(1, n));
    std::vector<double> dwork(ldwork);
    std::vector<std::complex<double>> cwork(lcwork);
    Int info = 0;
    ab13dd_("C", "I", "S", "D", &n, &m, &p, fpeak, a.data(), &lda, e.data(), &lde, b.data(), &ldb,
            c.data(), &ldc, d.data(), &ldd, gpeak, &relativeTolerance, iwork.data(), dwork.data(),
            &ldwork, cwork.data(), &lcwork, &info, 1, 1, 1, 1);
    checkInfo("AB13DD", info,
              {{1, "the matrix E is numerically singular"},
               {2, "the QR/QZ algorithm computing eigenvalues did not converge"},
               {3, "the SVD computing singular values did not converge"},
               {4, "the tolerance is too small: the iteration did not converge in 30 steps"}});
    if (gpeak[1] == 0.0)
        throw std::domain_error("linfNorm: the gain is infinite (a pole on the imaginary axis)");
    PeakGain result;
    result.gain = gpeak[0] / gpeak[1];
    result.frequency = fpeak[1] == 0.0 ? std::numeric_limits<double>::infinity() : fpeak[0] / fpeak[1];
    return result;
}

namespace {

std::vector<double> sweepGrid(const lti::StateSpace& sys, const SweepOptions& options) {
    std::vector<double> grid{0.0};
    double slowest = std::numeric_limits<double>::infinity(), fastest = 0.0;
    if (sys.states() > 0) {
        const Eigen::EigenSolver<Eigen::MatrixXd> eig(sys.A, false);
        for (const auto& pole : eig.eigenvalues()) {
            const double magnitude = std::abs(pole);
            if (magnitude > 0.0) {
                slowest = std::min(slowest, magnitude);
                fastest = std::max(fastest, magnitude);
                grid.push_back(magnitude);
            }
            if (pole.imag() > 0.0) grid.push_back(pole.imag());
        }
    }
    if (fastest == 0.0) slowest = fastest = 1.0;  // static gain or integrators only
    const double lo = options.minFrequency > 0.0 ? options.minFrequency : slowest / 100.0;
    const double hi = options.maxFrequency > 0.0 ? options.maxFrequency : fastest * 100.0;
    if (!(hi > lo)) throw std::invalid_argument("peakGainBySweep: empty frequency range");
    if (options.pointsPerDecade < 1) throw std::invalid_argument("peakGainBySweep: pointsPerDecade < 1");
    const int points = static_cast<int>(std::ceil(std::log10(hi / lo) * options.pointsPerDecade)) + 1;
    for (int i = 0; i < points; ++i) grid.push_back(lo * std::pow(hi / lo, double(i) / (points - 1)));
    std::sort(grid.begin(), grid.end());
    grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
    return grid;
}

// Golden-section search for the maximum of the gain in log-frequency on [lo, hi].
PeakGain refinePeak(const FrequencyResponse& response, double lo, double hi) {
    const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
    double a = std::log(lo), b = std::log(hi);
    double x1 = b - ratio * (b - a), x2 = a + ratio * (b - a);
    double f1 = response.maxSingularValue(std::exp(x1)), f2 = response.maxSingularValue(std::exp(x2));
    while (b - a > 1e-12) {
        if (f1 > f2) {
            b = x2; x2 = x1; f2 = f1;
            x1 = b - ratio * (b - a);
            f1 = response.maxSingularValue(std::exp(x1));
        } else {
            a = x1; x1 = x2; f1 = f2;
            x2 = a + ratio * (b - a);
            f2 = response.maxSingularValue(std::exp(x2));
        }
    }
    return f1 > f2 ? PeakGain{f1, std::exp(x1)} : PeakGain{f2, std::exp(x2)};
}

}  // namespace

PeakGain peakGainBySweep(const lti::StateSpace& sys, const SweepOptions& options) {
    const FrequencyResponse response(sys);
    const std::vector<double> grid = sweepGrid(sys, options);
    std::vector<double> gains(grid.size());
    for (std::size_t i = 0; i < grid.size(); ++i) gains[i] = response.maxSingularValue(grid[i]);

    PeakGain best{response.maxSingularValue(std::numeric_limits<double>::infinity()),
                  std::numeric_limits<double>::infinity()};
    std::vector<std::size_t> localMaxima;
    for (std::size_t i = 0; i < grid.size(); ++i) {
        if (gains[i] > best.gain) best = {gains[i], grid[i]};
        const bool aboveLeft = i == 0 || gains[i] >= gains[i - 1];
        const bool aboveRight = i + 1 == grid.size() || gains[i] >= gains[i + 1];
        if (aboveLeft && aboveRight && i > 0 && i + 1 < grid.size()) localMaxima.push_back(i);
    }
    std::sort(localMaxima.begin(), localMaxima.end(),
              [&](std::size_t l, std::size_t r) { return gains[l] > gains[r]; });
    if (localMaxima.size() > static_cast<std::size_t>(std::max(0, options.refinedPeaks)))
        localMaxima.resize(std::max(0, options.refinedPeaks));
    for (const std::size_t i : localMaxima) {
        // The bracket must be positive for a log-frequency search; omega = 0 is its own sample.
        const double lo = grid[i - 1] > 0.0 ? grid[i - 1] : grid[i] * 1e-3;
        const PeakGain refined = refinePeak(response, lo, grid[i + 1]);
        if (refined.gain > best.gain) best = refined;
    }
    return best;
}

}  // namespace avcosim::robust
