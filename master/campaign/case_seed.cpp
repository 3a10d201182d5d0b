#include "master/campaign/case_seed.hpp"

namespace avcosim::campaign {

namespace {

constexpr std::uint64_t kGoldenGamma = 0x9e3779b97f4a7c15ULL;

std::uint64_t mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

}  // namespace

std::uint64_t caseSeed(std::uint64_t campaignSeed, std::uint64_t plantIndex, CaseStream stream) {
    // Each input through its own mixing round, so that (seed, plant) pairs never coincide.
    std::uint64_t z = mix(campaignSeed + kGoldenGamma);
    z = mix(z ^ (plantIndex + 1) * kGoldenGamma);
    return mix(z ^ static_cast<std::uint64_t>(stream) * kGoldenGamma);
}

double UniformStream::next() {
    state_ += kGoldenGamma;
    return static_cast<double>(mix(state_) >> 11) * 0x1.0p-53;
}

}  // namespace avcosim::campaign
