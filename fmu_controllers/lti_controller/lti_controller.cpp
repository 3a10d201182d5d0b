// LtiController: a linear controller read from a state-space JSON resource (core/lti format),
// run exactly over each communication step with its measurements held (zero-order hold).
//
// Inputs y1..y4 feed the controller's inputs in order (a system with m < 4 inputs uses y1..ym);
// its outputs drive u1, u2 in order (unused outputs stay 0). Before enableTime the outputs are 0
// and the controller state is held at 0: the controller starts from rest at the first
// communication point at or after enableTime, where u = D y.
//
// Several FMUs are built from this file (see CMakeLists.txt: add_lti_controller_fmu); each states
// its identity at compile time: AVCOSIM_CONTROLLER_ID (model name and identifier),
// AVCOSIM_CONTROLLER_GUID, AVCOSIM_CONTROLLER_DESCRIPTION and AVCOSIM_CONTROLLER_FILE (the
// default controllerFile, shipped in its resources).
#include "fmi/unit.hpp"
#include "core/lti/held_input_stepper.hpp"
#include "fmu_controllers/lti_controller/shared_controller_models.hpp"

#include <array>
#include <cmath>
#include <filesystem>
#include <optional>

namespace avcosim::units {
namespace {

const std::string kUnitName = AVCOSIM_CONTROLLER_ID;

constexpr std::size_t kMaxInputs = 4;
constexpr std::size_t kMaxOutputs = 2;

class LtiController final : public fmi::Unit {
public:
    void declare(fmi::Registry& r) override {
        const std::vector<std::string> allInputs{"y1", "y2", "y3", "y4"};
        for (std::size_t i = 0; i < kMaxInputs; ++i)
            r.real(y_[i], {.name = allInputs[i], .causality = fmi::Causality::input,
                           .description = "measurement " + std::to_string(i + 1) + " (controller input)"});
        for (std::size_t i = 0; i < kMaxOutputs; ++i)
            r.real(u_[i], {.name = "u" + std::to_string(i + 1), .causality = fmi::Causality::output,
                           .description = "control " + std::to_string(i + 1) + ": C x + D y, 0 before enableTime",
                           .dependsOn = allInputs});
        r.string(controllerFile_, {.name = "controllerFile", .causality = fmi::Causality::parameter,
                                   .variability = fmi::Variability::fixed,
                                   .description = "state-space JSON: relative to resources/, an absolute path or "
                                                  "a file: URI"});
        r.real(enableTime_, {.name = "enableTime", .causality = fmi::Causality::parameter,
                             .variability = fmi::Variability::fixed, .unit = "s",
                             .description = "before it the outputs are 0 and the controller state rests at 0"});
        r.integer(nStates_, {.name = "nStates", .causality = fmi::Causality::calculatedParameter,
                             .variability = fmi::Variability::fixed, .description = "order of the controller"});
    }

    void initialize(const fmi::Context& context, double startTime) override {
        if (controllerFile_.empty()) throw fmi::UnitError(kUnitName + ": parameter controllerFile is empty");
        std::shared_ptr<const lti::StateSpace> model;
        std::filesystem::path file;
        try {
            file = context.resourceFile(controllerFile_);
            model = sharedControllerModel(file);
        } catch (const std::exception& e) {
            throw fmi::UnitError(kUnitName + ": controllerFile '" + controllerFile_ + "': " + e.what());
        }
        const lti::StateSpace& system = *model;
        if (system.inputCount() > static_cast<Eigen::Index>(kMaxInputs) ||
            system.outputCount() > static_cast<Eigen::Index>(kMaxOutputs))
            throw fmi::UnitError(kUnitName + ": controllerFile '" + controllerFile_ + "' has " +
                                 std::to_string(system.inputCount()) + " inputs and " +
                                 std::to_string(system.outputCount()) + " outputs; at most " +
                                 std::to_string(kMaxInputs) + " and " + std::to_string(kMaxOutputs) + " are supported");
        context.log("logController", "loaded " + file.string() + ": " + std::to_string(system.states()) + " states, " +
                                         (system.isDiscrete() ? "discrete, sample time " + std::to_string(system.sampleTime) + " s"
                                                              : std::string("continuous")));
        nStates_ = static_cast<int>(system.states());
        stepper_.emplace(std::move(model));
        time_ = startTime;
        u_.fill(0.0);
        computeOutputs();
    }

    void computeOutputs() override {
        if (!enabled(time_)) {
            u_.fill(0.0);
            return;
        }
        stepper_->output(inputs(), Eigen::Map<Eigen::VectorXd>(u_.data(), stepper_->system().outputCount()));
    }

    void doStep(double t, double h) override {
        try {
            // The exact map changes only with h; instances of the same controller share it.
            if (!stepper_->isPreparedFor(h)) stepper_->prepare(sharedStepMap(stepper_->sharedSystem(), h));
        } catch (const std::invalid_argument& e) {
            throw fmi::UnitError(kUnitName + ": " + e.what());
        }
        if (enabled(t)) stepper_->advance(inputs());
        time_ = t + h;
        computeOutputs();
    }

    void saveState(fmi::StateWriter& out) const override {
        const Eigen::VectorXd& x = stepper_->state();
        out.doubles(std::vector<double>(x.data(), x.data() + x.size()));
        out.value(time_);
    }

    void loadState(fmi::StateReader& in) override {
        std::vector<double> x;
        in.doubles(x);
        in.value(time_);
        if (static_cast<Eigen::Index>(x.size()) != stepper_->system().states())
            throw fmi::UnitError(kUnitName + ": saved state has " + std::to_string(x.size()) +
                                 " controller states, the controller has " + std::to_string(nStates_));
        stepper_->setState(Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size())));
    }

private:
    Eigen::Map<const Eigen::VectorXd> inputs() const {
        return {y_.data(), stepper_->system().inputCount()};
    }
    // Communication points computed by the master may miss enableTime by rounding.
    bool enabled(double t) const { return t >= enableTime_ - 1e-9 * std::max(1.0, std::abs(enableTime_)); }

    std::array<double, kMaxInputs> y_{};
    std::array<double, kMaxOutputs> u_{};
    std::string controllerFile_ = AVCOSIM_CONTROLLER_FILE;
    double enableTime_ = 0.0;
    int nStates_ = 0;
    std::optional<lti::HeldInputStepper> stepper_;
    double time_ = 0.0;
};

}  // namespace
}  // namespace avcosim::units

avcosim::fmi::UnitInfo avcosimUnitInfo() {
    avcosim::fmi::UnitInfo info;
    info.modelName = AVCOSIM_CONTROLLER_ID;
    info.modelIdentifier = AVCOSIM_CONTROLLER_ID;
    info.guid = AVCOSIM_CONTROLLER_GUID;
    info.description = AVCOSIM_CONTROLLER_DESCRIPTION;
    info.logCategories = {"logController"};
    info.units = {{.name = "s", .s = 1}};
    info.defaultExperiment = {.startTime = 0.0, .stopTime = 1.0, .stepSize = 1e-3};
    return info;
}

std::unique_ptr<avcosim::fmi::Unit> avcosimMakeUnit() { return std::make_unique<avcosim::units::LtiController>(); }
