#include "core/signal/coloured_noise.hpp"

#include <cmath>
#include <iterator>
#include <sstream>
#include <stdexcept>

namespace avcosim::signal {

ColouredNoise::ColouredNoise(double whiteStd, double gain, double pole, std::uint64_t seed)
    : white_(whiteStd, seed), gain_(gain), pole_(pole) {
    if (!std::isfinite(gain)) throw std::invalid_argument("colouring filter gain must be finite");
    if (!std::isfinite(pole) || pole <= 0.0)
        throw std::invalid_argument("colouring filter pole must be finite and > 0 (a stable filter), got " +
                                    std::to_string(pole));
}

ColouredNoise ColouredNoise::fromIntensity(double intensity, double gain, double pole, std::uint64_t seed) {
    if (!std::isfinite(intensity) || intensity <= 0.0)
        throw std::invalid_argument("white noise intensity must be finite and > 0, got " + std::to_string(intensity));
    ColouredNoise noise(1.0, gain, pole, seed);
    noise.intensity_ = intensity;
    return noise;
}

double ColouredNoise::advance(double h) {
    if (h != cachedStep_) {
        if (!(h > 0.0)) throw std::invalid_argument("coloured noise step must be > 0");
        decay_ = std::exp(-pole_ * h);
        // expm1 keeps the input gain accurate when pole * h is tiny.
        inputGain_ = -gain_ * std::expm1(-pole_ * h) / pole_;
        if (intensity_ > 0.0) inputGain_ *= std::sqrt(intensity_ / h);
        cachedStep_ = h;
    }
    output_ = decay_ * output_ + inputGain_ * white_.next();
    return output_;
}

std::string ColouredNoise::saveState() const {
    std::ostringstream out;
    out.precision(17);
    out << output_ << '\n' << white_.saveState();
    return out.str();
}

void ColouredNoise::loadState(const std::string& text) {
    std::istringstream in(text);
    double output = 0.0;
    in >> output;
    if (in.fail()) throw std::invalid_argument("unreadable coloured noise state");
    std::string whiteState((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    white_.loadState(whiteState);
    output_ = output;
}

}  // namespace avcosim::signal
