// The generalized plant of the robust study (Annex A's Plantaic), assembled from named blocks with
// lti::connect: [dist, noise1, noise2, u] -> [e1 = Wu u, e2 = WP am2, e3 = Wacc3 am3,
// m1 = am2 + 0.001 noise1, m2 = am3 + 0.05 noise2].
#pragma once

#include "core/lti/state_space.hpp"
#include "core/plant/structure.hpp"
#include "core/robust_problem/cart_model.hpp"

#include <string>
#include <vector>

namespace avcosim::robust_problem {

enum class SensorNoise {
    Independent,  // noise1 -> m1 and noise2 -> m2: D21 has full row rank
    Shared,       // Annex A's one input "noise" feeding both measurements: D21 has rank 1
};

struct GeneralizedPlantOptions {
    SensorNoise noise = SensorNoise::Independent;
    // Adds the channels of the two dynamic uncertainties as the first inputs and outputs:
    // wT, wunc in and zT, zunc out, closed by wT = deltaT zT (|deltaT| <= 0.4) and
    // wunc = unc zunc (|unc| <= 0.35), as Annex A writes them:
    //   force on the cart = fs + wT,       zT = Wunmod fs          (1 + deltaT Wunmod)
    //   fs = ActNom (u + wunc),            zunc = Wunc u           ActNom (1 + Wunc unc)
    // Without them (the nominal plant) the two weights have no effect and are left out.
    bool dynamicUncertaintyChannels = false;
    // Annex A's design model, or the accelerations as the plant unit measures them.
    AccelerationModel accelerations = AccelerationModel::Study;
};

// Names of the external signals, in order, for the given options.
std::vector<std::string> generalizedPlantInputs(const GeneralizedPlantOptions& options);
std::vector<std::string> generalizedPlantOutputs(const GeneralizedPlantOptions& options);

// Built on studyCartModel(structure): 11 states nominally (6 carts, actuator, Wdist, Wu, WP,
// Wacc3), 13 with the uncertainty channels (+ Wunmod, Wunc).
lti::StateSpace generalizedPlant(const plant::Structure& structure, const GeneralizedPlantOptions& options = {});

// Measurements and controls of the generalized plant (the last outputs and inputs).
inline constexpr int kMeasurements = 2;  // m1, m2
inline constexpr int kControls = 1;      // u

}  // namespace avcosim::robust_problem
