#include "master/studies/study_registry.hpp"

#include "master/studies/adaptive/adaptive_study.hpp"
#include "master/studies/closed_loop/closed_loop_study.hpp"
#include "master/studies/comparison/comparison_study.hpp"
#include "master/studies/identification/identification_study.hpp"
#include "master/studies/robust/robust_study.hpp"

#include <stdexcept>

namespace avcosim::master {

const std::vector<StudyEntry>& studies() {
    static const std::vector<StudyEntry> all{
        {"closed_loop", "robust-study plant with an LQG controller: Jacobi and Gauss-Seidel vs the monolithic solution",
         runClosedLoopStudy},
        {"identification", "NLMS identification of the four paths of the adaptive-study plant, lengths 500/800/1000",
         identification_study::runIdentificationStudy},
        {"adaptive", "FxLMS, feedback FxLMS and RLS with coupling compensation on the continuous plant and on FIR models",
         adaptive_study::runAdaptiveStudy},
        {"robust", "H-infinity, complex and mixed mu, order reduction and worst case (ch. 4), co-simulated through the units",
         runRobustStudy},
        {"comparison", "best robust (H-infinity) vs best adaptive (RLS) on the wide-band plant, periodic and non-periodic "
                       "disturbances, attenuation, effort and time per sample (ch. 6)",
         comparison::runComparisonStudy},
    };
    return all;
}

std::filesystem::path runStudy(const std::string& name, const std::filesystem::path& outputRoot) {
    for (const auto& entry : studies()) {
        if (entry.name != name) continue;
        const auto folder = outputRoot / name;
        std::filesystem::remove_all(folder);
        std::filesystem::create_directories(folder);
        entry.run(std::filesystem::absolute(folder));
        return folder;
    }
    std::string known;
    for (const auto& entry : studies()) known += (known.empty() ? "" : ", ") + entry.name;
    throw std::invalid_argument("unknown study '" + name + "' (known: " + known + ")");
}

}  // namespace avcosim::master
