// The two loops each controller runs in, open for the first half and closed from enableTime on:
//  - continuous: ThreeCartPlant.fmu (adaptive_study), DisturbanceSource.fmu (the case's multisine)
//    and the controller's unit, co-simulated by the master with Gauss-Seidel ordering, plant
//    first, so that the control computed from the residual at t_n is held over [t_n, t_n+1]:
//    the path the controller sees is then the identified response, h[0] = 0;
//  - fir: the study's loop, FIR models of the four paths and the core filter, computed directly:
//    e(n) = (P d)(n) + (S u)(n) + noise,  x(n) = (I d)(n) + (F u)(n) + noise, the coupling F u
//    in the reference only for the controllers that compensate it (Annex C3; C1 has none).
#pragma once

#include "master/stepping/run_requests.hpp"
#include "master/studies/common/control_cases.hpp"
#include "master/system/system_description.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace avcosim::master::adaptive_study {

struct LoopTiming {
    double stopTime = 0.0;
    double enableTime = 0.0;
};

struct LoopRecord {
    std::vector<double> time, am2, u, d;  // one value per sample, start included
    double secondsPerSample = 0.0;        // continuous: whole co-simulation; fir: the controller alone
};

// The continuous loop of one case as a system (its units, parameters and connections) and the
// run the study makes of it: Gauss-Seidel on the 1600 Hz grid, recording plant.am2, controller.u
// and disturbance.d to <tag>_record.csv in folder. Throws when a unit is not found.
SystemDescription continuousLoopSystem(const std::filesystem::path& folder, const std::string& tag,
                                       const ControlCase& c, const LoopTiming& timing,
                                       const std::string& secondaryFile, const std::string& couplingFile,
                                       int noiseSeed);
RunRequest continuousLoopRequest(const std::filesystem::path& folder, const std::string& tag,
                                 const LoopTiming& timing);

// Runs continuousLoopSystem as continuousLoopRequest says; writes <tag>.ssd and the master's record
// <tag>_record.csv into folder (products: the loop is scored from memory). Throws when the run fails.
LoopRecord runContinuousLoop(const std::filesystem::path& folder, const std::string& tag, const ControlCase& c,
                             const LoopTiming& timing, const std::string& secondaryFile,
                             const std::string& couplingFile, int noiseSeed);

struct FirPlant {
    std::vector<double> primary, secondary, coupling, image;  // d -> am2, u -> am2, u -> am1, d -> am1
};

// Throws std::runtime_error with the filter's message if the controller fails.
LoopRecord runFirLoop(const ControlCase& c, const FirPlant& plant, const PathEstimates& estimates,
                      const LoopTiming& timing, int noiseSeed);

// Writes time, am2, u, d.
void writeLoopCsv(const std::filesystem::path& file, const LoopRecord& record);

}  // namespace avcosim::master::adaptive_study
