// The random streams of a campaign case. Every stream is a function of the campaign seed, the
// plant's index and the stream's purpose only, never of the order in which cases run or of how
// they are split over processes: a case gives the same numbers wherever and whenever it runs.
#pragma once

#include <cstdint>

namespace avcosim::campaign {

enum class CaseStream : std::uint64_t { plantParameters = 1, sensorNoise = 2, disturbanceTones = 3, disturbanceNoise = 4 };

// A 64-bit seed for the stream, mixed by SplitMix64 (Steele, Lea, Flood 2014) so that
// neighbouring plants and seeds get unrelated streams.
std::uint64_t caseSeed(std::uint64_t campaignSeed, std::uint64_t plantIndex, CaseStream stream);

// Uniform doubles in [0, 1) from a seed: SplitMix64 output, top 53 bits. Its sequence is fixed by
// its definition (not by a library's distribution), so every host draws the same values.
class UniformStream {
public:
    explicit UniformStream(std::uint64_t seed) : state_(seed) {}
    double next();

private:
    std::uint64_t state_;
};

}  // namespace avcosim::campaign
