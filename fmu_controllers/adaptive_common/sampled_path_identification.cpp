#include "fmu_controllers/adaptive_common/sampled_path_identification.hpp"

#include "core/adaptive/nlms.hpp"
#include "core/adaptive/study_sample_rate.hpp"
#include "core/signal/gaussian_noise.hpp"

#include <stdexcept>

namespace avcosim::controllers {

std::vector<double> identifySampledPath(const lti::StateSpace& path, const PathIdentificationSettings& settings) {
    path.validate();
    if (path.isDiscrete() || path.inputCount() != 1 || path.outputCount() != 1)
        throw std::invalid_argument("path identification needs a continuous single-input single-output path");
    const lti::StateSpace d = lti::discretizeZoh(path, 1.0 / adaptive::studySampleRate);
    adaptive::Nlms nlms({.length = settings.length, .stepSize = settings.stepSize,
                         .regularisation = settings.regularisation});
    signal::GaussianNoise excitation(settings.excitationStd, settings.excitationSeed);
    signal::GaussianNoise sensorNoise(settings.sensorNoiseStd, settings.sensorNoiseSeed);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(d.states()), next(d.states());
    double held = 0.0;  // the input held over the sample that ends now
    for (std::size_t n = 0; n < settings.samples; ++n) {
        const double response = (d.C * x)(0) + d.D(0, 0) * held + sensorNoise.next();
        const double u = excitation.next();
        nlms.adapt(u, response);
        if (nlms.status() != adaptive::FilterStatus::running)
            throw std::runtime_error("path identification failed at sample " + std::to_string(n) + ": " +
                                     nlms.message());
        next.noalias() = d.A * x + d.B.col(0) * u;
        x.swap(next);
        held = u;
    }
    return {nlms.weights().begin(), nlms.weights().end()};
}

}  // namespace avcosim::controllers
