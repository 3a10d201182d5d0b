// The robust controller of the final comparison: a nominal H-infinity design for the wide-band
// (adaptive-study) plant, measuring the same two accelerometers as the adaptive feedforward
// filter (am1 on the disturbed cart, am2 the residual) and driving the same actuator command u.
//
// Generalized plant, assembled by signal name with lti::connect:
//   dist -> Wdist -> d (force on the disturbed cart)     u -> one-sample Pade delay -> ua -> plant
//   e1 = Wu u,  e2 = WP am2,  e3 = wa am1,  m1 = am1 + noise n1,  m2 = am2 + noise n2
// Wdist is the study's colouring 8/(s+10); WP is flat over the band that holds the 27, 50 and
// 66 Hz modes and rolls off above it; Wu rises above the band, where the actuator 100/(s+80) is
// weak and the sampled loop's phase lag grows, so that the controller leaves that range alone.
// The weight wa on am1 (cart 1, an antinode of the 50 Hz mode) keeps that mode in view: cart 2
// sits at its node, so WP alone lets the design leave it with almost no damping, which the
// sampled loop's lag then destabilises.
#pragma once

#include "core/lti/state_space.hpp"
#include "core/plant/structure.hpp"
#include "core/robust/hinf_synthesis.hpp"

namespace avcosim::comparison_design {

struct WidebandWeights {
    double disturbanceGain = 8.0;   // Wdist = gain / (s + pole): the study's colouring filter
    double disturbancePole = 10.0;  // rad/s
    // Sensor noise on each measurement relative to the white noise driving Wdist (ratio of stds).
    double noiseScale = 1e-2;
    // WP = performanceGain * wb / (s + wb), wb = 2 pi performanceBandHz.
    double performanceGain = 16.0;
    double performanceBandHz = 150.0;
    double am1Gain = 1.0;  // wa
    // Wu = (controlGainHigh s + controlGainLow wc) / (s + wc), wc = 2 pi controlCornerHz:
    // controlGainLow at DC, rising from wc * low / high and reaching controlGainHigh above wc.
    double controlGainLow = 1.0;
    double controlGainHigh = 30.0;
    double controlCornerHz = 150.0;
    // The delay the co-simulated loop adds (zero-order hold and held measurements), modelled as a
    // first-order Pade approximation of this many seconds.
    double loopDelay = 1.0 / 1600.0;
};

// [dist, n1, n2, u] -> [e1, e2, e3, m1, m2], plant = plant::plantModel(structure); am1, am2 are
// the structure's accelerometers of those names. Throws std::invalid_argument when the structure
// has no accelerometer am1 or am2 or a weight is not positive.
lti::StateSpace widebandGeneralizedPlant(const plant::Structure& structure, const WidebandWeights& weights);

inline constexpr int kMeasurements = 2;  // m1, m2
inline constexpr int kControls = 1;      // u

struct WidebandHinfDesign {
    robust::HinfResult synthesis;  // verified gamma, closed loop
    lti::StateSpace controller;    // am1, am2 -> u (continuous)
    double seconds = 0.0;          // wall-clock time of the synthesis
};

// Optimal H-infinity design (core/robust's verified bisection). Throws as hinfSynthesis does.
WidebandHinfDesign designWidebandHinf(const plant::Structure& structure, const WidebandWeights& weights = {},
                                      const robust::HinfOptions& options = {});

}  // namespace avcosim::comparison_design
