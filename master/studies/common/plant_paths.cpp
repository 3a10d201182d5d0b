#include "master/studies/common/plant_paths.hpp"

#include "core/adaptive/study_sample_rate.hpp"
#include "master/studies/common/fmu_locator.hpp"
#include "core/lti/interconnect.hpp"
#include "core/plant/linear_models.hpp"
#include "core/plant/structure_loader.hpp"

#include <numeric>
#include <stdexcept>

namespace avcosim::master {

const std::array<PlantPath, 4>& plantPaths() {
    static const std::array<PlantPath, 4> paths{{
        {"primary", "global primary path d -> am2", "d", "am2"},
        {"secondary", "secondary path u -> am2", "u", "am2"},
        {"coupling", "feedback coupling u -> am1", "u", "am1"},
        {"image", "image of the disturbance d -> am1", "d", "am1"},
    }};
    return paths;
}

const PlantPath& plantPath(const std::string& key) {
    for (const auto& p : plantPaths())
        if (p.key == key) return p;
    throw std::invalid_argument("no plant path '" + key + "'");
}

std::vector<double> trueImpulseResponse(const PlantPath& path, std::size_t taps) {
    const lti::StateSpace plant = plant::plantModel(plant::loadStructure(plantStructureFile("adaptive_study")));
    // The plant model names accelerations a1, a2; the unit's am1, am2 add only sensor noise.
    const std::string acceleration = "a" + path.output.substr(2);
    const lti::StateSpace siso = lti::discretizeZoh(lti::selectSignals(plant, {acceleration}, {path.input}),
                                                    1.0 / adaptive::studySampleRate);
    std::vector<double> h(taps, 0.0);
    if (taps == 0) return h;
    Eigen::VectorXd x = siso.B.col(0);
    for (std::size_t k = 1; k < taps; ++k) {
        h[k] = (siso.C * x)(0);
        x = siso.A * x;
    }
    if (taps > 1) h[1] += siso.D(0, 0);
    return h;
}

double energyShare(const std::vector<double>& response, std::size_t taps) {
    const auto square = [](double acc, double v) { return acc + v * v; };
    const double total = std::accumulate(response.begin(), response.end(), 0.0, square);
    const auto end = response.begin() + std::ptrdiff_t(std::min(taps, response.size()));
    return std::accumulate(response.begin(), end, 0.0, square) / total;
}

}  // namespace avcosim::master
