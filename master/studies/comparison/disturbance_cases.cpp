#include "master/studies/comparison/disturbance_cases.hpp"

#include "master/studies/common/study_systems.hpp"

#include <cmath>
#include <cstdio>
#include <random>

namespace avcosim::master::comparison {

namespace {

constexpr std::size_t kTones = 12;

std::vector<double> uniform(std::size_t count, double from, double to, std::uint64_t seed) {
    std::mt19937_64 engine(seed);
    std::uniform_real_distribution<double> draw(from, to);
    std::vector<double> values(count);
    for (double& v : values) v = draw(engine);
    return values;
}

}  // namespace

signal::Multisine periodicTones(std::uint64_t seed) {
    signal::Multisine m{uniform(kTones, 0.1, 0.6, seed), uniform(kTones, 5.0, 150.0, seed + 1),
                        signal::randomPhases(kTones, seed + 2)};
    m.validate();
    return m;
}

double whiteStdForColouredRms(double rms, double h) {
    // The colouring filter held over each step (signal::ColouredNoise): y' = a y + g w with
    // a = exp(-p h), g = gain (1 - a) / p, so var y = g^2 var w / (1 - a^2).
    const double a = std::exp(-kWdistPole * h), g = kWdistGain * (1.0 - a) / kWdistPole;
    return rms * std::sqrt(1.0 - a * a) / g;
}

DisturbanceCase periodicDisturbance(std::uint64_t seed) {
    const signal::Multisine m = periodicTones(seed);
    double meanSquare = 0.0;
    for (const double a : m.amplitudes) meanSquare += 0.5 * a * a;
    std::string tones;
    for (std::size_t i = 0; i < m.amplitudes.size(); ++i) {
        char text[48];
        std::snprintf(text, sizeof text, "%s%.2f N at %.1f Hz", i ? ", " : "", m.amplitudes[i], m.frequenciesHz[i]);
        tones += text;
    }
    return {"periodic",
            "periodic (12-tone multisine)",
            true,
            disturbanceUnit(MultisineDisturbance{m}),
            std::sqrt(meanSquare),
            "Periodic: " + tones + " (seed " + std::to_string(seed) + ")."};
}

DisturbanceCase nonPeriodicDisturbance(std::uint64_t seed, double forceRms, double h) {
    const double white = whiteStdForColouredRms(forceRms, h);
    char text[160];
    std::snprintf(text, sizeof text,
                  "Non-periodic: white noise of std %.4g N held over each 1/1600 s step through 8/(s+10) "
                  "(seed %llu), force RMS %.3f N.", white, static_cast<unsigned long long>(seed), forceRms);
    return {"non_periodic",
            "non-periodic (coloured noise 8/(s+10))",
            false,
            disturbanceUnit(ColouredNoiseDisturbance{
                .noiseStd = white, .seed = seed, .filterGain = kWdistGain, .filterPole = kWdistPole}),
            forceRms,
            text};
}

}  // namespace avcosim::master::comparison
