#include "master/studies/robust/plant_realisation.hpp"

#include "core/lti/frequency_response.hpp"
#include "core/robust_problem/study_weights.hpp"
#include "core/robust_problem/uncertain_plant.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace avcosim::master {

namespace {

using Complex = std::complex<double>;
constexpr double kNominalPole = 50.0;
constexpr double kMaxDelay = 0.05;
constexpr int kDelaySteps = 50;

Complex siso(const lti::StateSpace& s, double w) { return lti::freqResponse(s, w)(0, 0); }

const lti::StateSpace& dynamicValue(const robust::WorstCase& wc, const char* name) {
    const auto it = wc.perturbation.find(name);
    if (it == wc.perturbation.end() || !std::holds_alternative<lti::StateSpace>(it->second))
        throw std::invalid_argument(std::string("worst case has no dynamic value for ") + name);
    return std::get<lti::StateSpace>(it->second);
}

double realValue(const robust::WorstCase& wc, const char* name) {
    const auto it = wc.perturbation.find(name);
    if (it == wc.perturbation.end() || !std::holds_alternative<double>(it->second))
        throw std::invalid_argument(std::string("worst case has no value for parameter ") + name);
    return std::get<double>(it->second);
}

// The worst case's input multiplier at w (its dynamic blocks evaluated there).
Complex analysedMultiplier(const robust::WorstCase& wc, double w) {
    using namespace robust_problem;
    const Complex forceError = siso(unmodelledDynamicsWeight("a", "b"), w) * siso(dynamicValue(wc, kDelayElement), w);
    const Complex actuatorError = siso(actuatorUncertaintyWeight("a", "b"), w) * siso(dynamicValue(wc, kActuatorElement), w);
    return (1.0 + forceError) * (1.0 + actuatorError);
}

// The unit's multiplier over the nominal actuator: e^(-jw tau) g (jw + 50) / (50 (jw + p)).
Complex unitMultiplier(const PlantRealisation& p, double w) {
    const Complex jw(0.0, w);
    return std::exp(-jw * p.inputDelay) * p.actuatorGain * (jw + kNominalPole) / (kNominalPole * (jw + p.actuatorPole));
}

}  // namespace

WorstCaseRealisation realiseWorstCase(const robust::WorstCase& wc, std::size_t springs) {
    WorstCaseRealisation r;
    r.frequency = wc.frequency;
    const double w = wc.frequency;
    if (!(w > 0.0) || !std::isfinite(w))
        throw std::invalid_argument("worst case at frequency " + std::to_string(w) +
                                    ": only a positive finite frequency can be matched by delay and actuator");
    r.plant.stiffness.assign(springs, realValue(wc, "k"));
    r.plant.damping.assign(springs, realValue(wc, "b"));
    r.analysedMultiplier = analysedMultiplier(wc, w);

    // g / (jw + p) = m e^(jw tau) / (jw + 50) * 50  =>  (jw + p) / g = 1 / that.
    bool found = false;
    for (int i = kDelaySteps; i >= 0 && !found; --i) {
        const double tau = kMaxDelay * i / kDelaySteps;
        const Complex target = r.analysedMultiplier * std::exp(Complex(0.0, w * tau)) * kNominalPole / Complex(kNominalPole, w);
        const Complex inverse = 1.0 / target;
        if (inverse.imag() <= 0.0 || inverse.real() <= 0.0) continue;
        r.plant.inputDelay = tau;
        r.plant.actuatorGain = w / inverse.imag();
        r.plant.actuatorPole = inverse.real() * r.plant.actuatorGain;
        found = true;
    }
    if (!found) {
        r.note = "the worst-case multiplier has a phase no delay up to 0.05 s and first-order actuator reach; "
                 "realised k and b only, nominal actuator, no delay. ";
        r.plant.inputDelay = 0.0;
    }
    r.realisedMultiplier = unitMultiplier(r.plant, w);
    for (const double f : lti::logspace(std::log10(w / 3.0), std::log10(3.0 * w), 41))
        r.bandMismatch = std::max(r.bandMismatch, std::abs(unitMultiplier(r.plant, f) - analysedMultiplier(wc, f)) /
                                                      std::abs(analysedMultiplier(wc, f)));
    char text[512];
    std::snprintf(text, sizeof text,
                  "k = %.4g N/m, b = %.4g N.s/m on every spring; input delay %.3g s; actuator %.4g/(s + %.4g) "
                  "(nominal 50/(s + 50)). Input multiplier at %.4g rad/s: analysed %.4f%+.4fj, realised %.4f%+.4fj; "
                  "largest relative mismatch over [w/3, 3w]: %.3g.",
                  r.plant.stiffness.front(), r.plant.damping.front(), r.plant.inputDelay, r.plant.actuatorGain,
                  r.plant.actuatorPole, w, r.analysedMultiplier.real(), r.analysedMultiplier.imag(),
                  r.realisedMultiplier.real(), r.realisedMultiplier.imag(), r.bandMismatch);
    r.note += text;
    return r;
}

}  // namespace avcosim::master
