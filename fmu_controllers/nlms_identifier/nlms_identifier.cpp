// NlmsIdentifier: identifies the FIR response of a path by playing white-noise excitation into it
// and adapting an NLMS filter to the response measured back (Annex B of the study).
//
// Timing: at step n the excitation output since t(n) is u(n) and the response input r(n) was
// measured with u(n-1), u(n-2), ... held before it, so the estimate h[k] weighs u(n-k) and h[0]
// comes out near zero, as the exact sampled response of a strictly proper path.
#include "core/adaptive/fir_file.hpp"
#include "core/adaptive/misalignment.hpp"
#include "core/adaptive/nlms.hpp"
#include "core/adaptive/study_sample_rate.hpp"
#include "fmu_controllers/adaptive_common/filter_state.hpp"
#include "fmu_controllers/adaptive_common/sampled_unit.hpp"
#include "fmi/unit.hpp"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <random>

namespace avcosim::controllers {

using namespace avcosim::fmi;

namespace {

// Whether file (relative names from the working directory) lies in folder or below it.
bool isInside(const std::filesystem::path& file, const std::filesystem::path& folder) {
    const auto f = std::filesystem::weakly_canonical(std::filesystem::absolute(file));
    const auto d = std::filesystem::weakly_canonical(folder);
    return std::mismatch(d.begin(), d.end(), f.begin(), f.end()).first == d.end();
}

}  // namespace

class NlmsIdentifier final : public Unit {
public:
    void declare(Registry& r) override {
        r.real(response_, {.name = "response", .causality = Causality::input,
                           .description = "measured response of the path to the excitation"});
        r.real(excitation_, {.name = "excitation", .causality = Causality::output,
                             .description = "white-noise excitation played into the path"});
        r.real(error_, {.name = "error", .causality = Causality::output,
                        .description = "a priori estimation error: response minus the estimate's prediction"});
        r.real(misalignment_, {.name = "misalignment", .causality = Causality::output,
                               .description = "misalignment of the estimate against trueResponseFile, dB "
                                              "(0 when no true response is given)"});
        r.integer(length_, {.name = "length", .causality = Causality::parameter, .variability = Variability::fixed,
                            .description = "number of FIR taps estimated"});
        r.real(stepSize_, {.name = "stepSize", .causality = Causality::parameter, .variability = Variability::fixed,
                           .description = "NLMS step size mu, 0 < mu < 2"});
        r.real(regularisation_, {.name = "regularisation", .causality = Causality::parameter,
                                 .variability = Variability::fixed,
                                 .description = "eps of the step mu / (eps + ||x||^2)"});
        r.real(excitationStd_, {.name = "excitationStd", .causality = Causality::parameter,
                                .variability = Variability::fixed, .description = "standard deviation of the excitation"});
        r.integer(seed_, {.name = "seed", .causality = Causality::parameter, .variability = Variability::fixed,
                          .description = "seed of the excitation"});
        r.string(estimateFile_, {.name = "estimateFile", .causality = Causality::parameter,
                                 .variability = Variability::fixed,
                                 .description = "FIR file the estimate is written to when the run terminates (.json or "
                                                "text; relative to the working directory; empty, the default: not "
                                                "written; never inside the FMU's resources/)"});
        r.string(trueResponseFile_, {.name = "trueResponseFile", .causality = Causality::parameter,
                                     .variability = Variability::fixed,
                                     .description = "FIR file of the true response, for the misalignment output "
                                                    "(relative to resources/; empty: none)"});
    }

    void initialize(const Context& context, double) override {
        if (!(excitationStd_ > 0.0)) throw UnitError("NlmsIdentifier: excitationStd must be positive");
        // The resources/ folder is the FMU's own: an estimate written there would change what the
        // next instance of the unit reads.
        if (!estimateFile_.empty() && isInside(estimateFile_, context.resourceDirectory()))
            throw UnitError("NlmsIdentifier: estimateFile '" + estimateFile_ + "' lies inside the FMU's resources/ (" +
                            context.resourceDirectory() + "); write the estimate elsewhere");
        nlms_.emplace(adaptive::NlmsOptions{.length = filterLength(length_, "NlmsIdentifier", "length"),
                                            .stepSize = stepSize_,
                                            .regularisation = regularisation_});
        truth_.clear();
        if (!trueResponseFile_.empty())
            truth_ = loadPathParameter(context, trueResponseFile_, "trueResponseFile", "NlmsIdentifier");
        rng_.seed(unsigned(seed_));
        noise_ = std::normal_distribution<double>(0.0, excitationStd_);
        error_ = misalignment_ = 0.0;
        excitation_ = noise_(rng_);
    }

    void doStep(double t, double h) override {
        runSamples(t, h, "NlmsIdentifier", [this](double) {
            error_ = nlms_->adapt(excitation_, response_);
            if (nlms_->status() != adaptive::FilterStatus::running) excitation_ = error_ = 0.0;
            requireRunning(nlms_->status(), nlms_->message());
            excitation_ = noise_(rng_);
        });
        if (!truth_.empty()) misalignment_ = adaptive::misalignmentDb(nlms_->weights(), truth_);
    }

    // The estimate after the last step, however long the run was.
    void terminate() override {
        if (estimateFile_.empty() || !nlms_) return;
        adaptive::writeFirFile(estimateFile_, {{nlms_->weights().begin(), nlms_->weights().end()},
                                               adaptive::studySampleRate});
    }

    void saveState(StateWriter& out) const override {
        saveFilter(out, *nlms_);
        saveRandom(out, rng_, noise_);
    }
    void loadState(StateReader& in) override {
        loadFilter(in, *nlms_);
        loadRandom(in, rng_, noise_);
    }

private:
    double response_ = 0.0, excitation_ = 0.0, error_ = 0.0, misalignment_ = 0.0;
    int length_ = 800;  // Annex B
    double stepSize_ = 0.6, regularisation_ = 1e-6, excitationStd_ = 1.0;
    int seed_ = 1;
    std::string estimateFile_;
    std::string trueResponseFile_;

    std::optional<adaptive::Nlms> nlms_;
    std::vector<double> truth_;
    std::mt19937 rng_;
    std::normal_distribution<double> noise_;
};

}  // namespace avcosim::controllers

avcosim::fmi::UnitInfo avcosimUnitInfo() {
    return avcosim::controllers::adaptiveUnitInfo(
        "NlmsIdentifier", "{3f6a2c51-7d0e-4b8a-9c13-a1d5e0b20401}",
        "NLMS identification of an FIR path under white-noise excitation, at 1600 Hz",
        30000 / avcosim::adaptive::studySampleRate);
}

std::unique_ptr<avcosim::fmi::Unit> avcosimMakeUnit() {
    return std::make_unique<avcosim::controllers::NlmsIdentifier>();
}
