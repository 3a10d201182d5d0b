#include "fmu_plant/disturbance_source/disturbance_source.hpp"

#include "core/signal/number_list.hpp"

#include <cmath>
#include <cstdint>

namespace avcosim::plant {

using fmi::Causality;

namespace {

fmi::VariableSpec parameter(std::string name, std::string unit, std::string description) {
    return {.name = std::move(name), .causality = Causality::parameter, .variability = fmi::Variability::fixed,
            .initial = fmi::Initial::exact, .unit = std::move(unit), .description = std::move(description)};
}

std::uint64_t seedOf(int seed) { return static_cast<std::uint32_t>(seed); }

}  // namespace

void DisturbanceSource::declare(fmi::Registry& r) {
    r.real(d_, {.name = "d", .causality = Causality::output, .unit = "N", .description = "disturbance force"});
    r.string(kindText_, parameter("kind", "", "coloured_noise, white_noise, multisine, step or impulse"));
    r.real(noiseStd_, parameter("noiseStd", "N", "standard deviation of the white noise (held over each step)"));
    r.integer(seed_, parameter("seed", "", "seed of the noise and of random multisine phases"));
    r.real(filterGain_, parameter("filterGain", "1/s", "coloured noise: gain of the colouring filter gain/(s + pole)"));
    r.real(filterPole_, parameter("filterPole", "1/s", "coloured noise: pole of the colouring filter, > 0"));
    r.string(amplitudes_, parameter("amplitudes", "", "multisine: amplitudes in N, comma-separated"));
    r.string(frequencies_, parameter("frequencies", "", "multisine: frequencies in Hz, comma-separated"));
    r.string(phases_, parameter("phases", "", "multisine: phases in rad, comma-separated (empty: all 0)"));
    r.boolean(randomPhases_, parameter("randomPhases", "", "multisine: phases drawn uniformly in [0, 2 pi) from seed"));
    r.real(stepAmplitude_, parameter("stepAmplitude", "N", "step: final value; impulse: height of the single sample"));
    r.real(stepTime_, parameter("stepTime", "s", "step: when it rises; impulse: the first communication point at "
                                                 "or after it carries the sample"));
    // Declared last: the value references of the earlier variables stay as they were.
    r.real(noiseIntensity_, parameter("noiseIntensity", "N2.s",
                                      "coloured noise: two-sided PSD of a continuous white noise, used instead of "
                                      "noiseStd when > 0 (sample std sqrt(noiseIntensity / h): the spectrum of d then "
                                      "does not depend on the step)"));
}

DisturbanceSource::Kind DisturbanceSource::parseKind(const std::string& text) {
    if (text == "coloured_noise") return Kind::colouredNoise;
    if (text == "white_noise") return Kind::whiteNoise;
    if (text == "multisine") return Kind::multisine;
    if (text == "step") return Kind::step;
    if (text == "impulse") return Kind::impulse;
    throw fmi::UnitError("kind '" + text + "' is not one of coloured_noise, white_noise, multisine, step, impulse");
}

void DisturbanceSource::buildMultisine() {
    multisine_.amplitudes = signal::parseNumberList(amplitudes_, "amplitudes");
    multisine_.frequenciesHz = signal::parseNumberList(frequencies_, "frequencies");
    const auto n = multisine_.amplitudes.size();
    if (n == 0) throw fmi::UnitError("kind multisine needs at least one amplitude and frequency");
    const bool phasesGiven = !signal::parseNumberList(phases_, "phases").empty();
    if (randomPhases_ && phasesGiven) throw fmi::UnitError("give phases or set randomPhases, not both");
    if (randomPhases_) multisine_.phasesRad = signal::randomPhases(n, seedOf(seed_));
    else if (phasesGiven) multisine_.phasesRad = signal::parseNumberList(phases_, "phases");
    else multisine_.phasesRad.assign(n, 0.0);
    multisine_.validate();
}

void DisturbanceSource::initialize(const fmi::Context&, double startTime) {
    kind_ = parseKind(kindText_);
    coloured_.reset();
    white_.reset();
    try {
        switch (kind_) {
        case Kind::colouredNoise:
            if (noiseIntensity_ != 0.0)
                coloured_.emplace(signal::ColouredNoise::fromIntensity(noiseIntensity_, filterGain_, filterPole_, seedOf(seed_)));
            else
                coloured_.emplace(noiseStd_, filterGain_, filterPole_, seedOf(seed_));
            break;
        case Kind::whiteNoise:
            // A held sample of continuous white noise has no step-free variance to offer here.
            if (noiseIntensity_ != 0.0) throw fmi::UnitError("noiseIntensity applies to coloured_noise; white_noise takes noiseStd");
            white_.emplace(noiseStd_, seedOf(seed_));
            break;
        case Kind::multisine: buildMultisine(); break;
        case Kind::step:
        case Kind::impulse:
            if (!std::isfinite(stepAmplitude_) || !std::isfinite(stepTime_))
                throw fmi::UnitError("stepAmplitude and stepTime must be finite");
            break;
        }
    } catch (const fmi::UnitError&) {
        throw;
    } catch (const std::exception& e) {
        throw fmi::UnitError(e.what());
    }
    time_ = startTime;
    impulseFired_ = false;
    updateOutput();
}

bool DisturbanceSource::reached(double eventTime) const {
    // A grid point t0 + n h that should equal eventTime may land a rounding error below it.
    return time_ >= eventTime - 1e-9 * (1.0 + std::abs(eventTime));
}

void DisturbanceSource::updateOutput() {
    switch (kind_) {
    case Kind::colouredNoise: d_ = coloured_->value(); break;
    case Kind::whiteNoise: d_ = white_->next(); break;
    case Kind::multisine: d_ = multisine_.value(time_); break;
    case Kind::step: d_ = reached(stepTime_) ? stepAmplitude_ : 0.0; break;
    case Kind::impulse: {
        const bool due = reached(stepTime_);
        d_ = due && !impulseFired_ ? stepAmplitude_ : 0.0;
        impulseFired_ = impulseFired_ || due;
        break;
    }
    }
}

void DisturbanceSource::doStep(double t, double h) {
    // The coloured noise integrates over the step; every other kind is a function of time.
    if (kind_ == Kind::colouredNoise) coloured_->advance(h);
    time_ = t + h;
    updateOutput();
}

void DisturbanceSource::saveState(fmi::StateWriter& out) const {
    out.value(time_);
    out.value(impulseFired_);
    out.text(coloured_ ? coloured_->saveState() : std::string());
    out.text(white_ ? white_->saveState() : std::string());
}

void DisturbanceSource::loadState(fmi::StateReader& in) {
    double time = 0.0;
    bool fired = false;
    std::string coloured, white;
    in.value(time);
    in.value(fired);
    in.text(coloured);
    in.text(white);
    // A generator's state is saved exactly when the kind has that generator.
    if (coloured.empty() == coloured_.has_value() || white.empty() == white_.has_value())
        throw fmi::UnitError("FMU state was not saved by a DisturbanceSource of kind " + kindText_);
    try {
        if (coloured_) coloured_->loadState(coloured);
        if (white_) white_->loadState(white);
    } catch (const std::exception& e) {
        throw fmi::UnitError(std::string("FMU state cannot be restored: ") + e.what());
    }
    time_ = time;
    impulseFired_ = fired;
}

}  // namespace avcosim::plant
