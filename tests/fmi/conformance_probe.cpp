// ConformanceProbe: a small unit that exercises every part of the export layer: a Real input with
// direct feedthrough, an integrator, parameters of every type (fixed and tunable), a calculated
// parameter, a String read from a resource file at initialization, hidden state, a log category,
// and a switch that makes every step fail with StepDiscarded.
#include <cstdio>
#include <fstream>
#include <string>

#include "fmi/unit.hpp"

namespace avcosim::fmi::probe {

class ConformanceProbe final : public Unit {
public:
    void declare(Registry& r) override {
        r.real(u_, {.name = "u", .causality = Causality::input, .unit = "m/s", .description = "input rate"});
        r.real(y_, {.name = "y", .causality = Causality::output, .unit = "m",
                    .description = "gain*u + x (direct feedthrough)", .dependsOn = {"u"}});
        r.real(x_, {.name = "x", .causality = Causality::output, .unit = "m", .description = "integral of rate*u"});
        r.real(averageInput_, {.name = "averageInput", .causality = Causality::output,
                               .description = "mean of u over the steps taken (hidden sum)"});
        r.integer(steps_, {.name = "steps", .causality = Causality::output, .variability = Variability::discrete,
                           .description = "steps taken since initialization, plus stepOffset"});
        r.string(greeting_, {.name = "greeting", .causality = Causality::output, .variability = Variability::discrete,
                             .description = "first line of the greeting resource"});
        r.real(gain_, {.name = "gain", .causality = Causality::parameter, .variability = Variability::fixed,
                       .description = "feedthrough gain"});
        r.real(rate_, {.name = "rate", .causality = Causality::parameter, .variability = Variability::tunable,
                       .description = "integration rate"});
        r.integer(stepOffset_, {.name = "stepOffset", .causality = Causality::parameter,
                                .variability = Variability::fixed, .description = "initial step count"});
        r.boolean(enabled_, {.name = "enabled", .causality = Causality::parameter, .variability = Variability::fixed,
                             .description = "false: y is 0"});
        r.boolean(discardSteps_, {.name = "discardSteps", .causality = Causality::parameter,
                                  .variability = Variability::tunable, .description = "true: every step is discarded"});
        r.string(greetingFile_, {.name = "greetingFile", .causality = Causality::parameter,
                                 .variability = Variability::fixed, .description = "resource file to read"});
        r.real(gainSquared_, {.name = "gainSquared", .causality = Causality::calculatedParameter,
                              .variability = Variability::fixed, .description = "gain^2"});
    }

    void initialize(const Context& context, double) override {
        context_ = &context;
        const std::string path = context.resourceFile(greetingFile_).string();
        std::ifstream in(path);
        if (!in) throw UnitError("ConformanceProbe: cannot open greeting resource '" + path + "'");
        std::getline(in, greeting_);
        context.log("logProbe", "read greeting from " + path);
        char tolerance[64] = "no tolerance defined";
        if (const auto t = context.tolerance()) std::snprintf(tolerance, sizeof tolerance, "tolerance %g", *t);
        context.log("logProbe", tolerance);
        gainSquared_ = gain_ * gain_;
        steps_ = stepOffset_;
        x_ = 0.0;
        hiddenSum_ = 0.0;
        averageInput_ = 0.0;
        computeOutputs();
    }

    void computeOutputs() override { y_ = enabled_ ? gain_ * u_ + x_ : 0.0; }

    void doStep(double, double h) override {
        if (discardSteps_) throw StepDiscarded("ConformanceProbe: discardSteps is true");
        x_ += rate_ * u_ * h;
        hiddenSum_ += u_;
        ++steps_;
        averageInput_ = hiddenSum_ / (steps_ - stepOffset_);
        computeOutputs();
    }

    void terminate() override {
        context_->log("logProbe", "finished after " + std::to_string(steps_ - stepOffset_) + " steps");
    }

    void saveState(StateWriter& out) const override { out.value(hiddenSum_); }
    void loadState(StateReader& in) override { in.value(hiddenSum_); }

private:
    double u_ = 0.0, y_ = 0.0, x_ = 0.0, averageInput_ = 0.0;
    int steps_ = 0;
    std::string greeting_;
    double gain_ = 2.0, rate_ = 1.0;
    int stepOffset_ = 3;
    bool enabled_ = true, discardSteps_ = false;
    std::string greetingFile_ = "greeting.txt";
    double gainSquared_ = 4.0;
    double hiddenSum_ = 0.0;  // not a declared variable: travels through saveState/loadState
    const Context* context_ = nullptr;
};

}  // namespace avcosim::fmi::probe

avcosim::fmi::UnitInfo avcosimUnitInfo() {
    avcosim::fmi::UnitInfo info;
    info.modelName = "ConformanceProbe";
    info.modelIdentifier = "ConformanceProbe";
    info.guid = "{5b0d6c1e-8f3a-4d27-9a61-c0ffee000001}";
    info.description = "Test unit of the avcosim FMI export layer";
    info.logCategories = {"logProbe"};
    info.units = {{.name = "m", .m = 1}, {.name = "m/s", .m = 1, .s = -1}};
    info.defaultExperiment = {.startTime = 0.0, .stopTime = 1.0, .stepSize = 0.01};
    return info;
}

std::unique_ptr<avcosim::fmi::Unit> avcosimMakeUnit() { return std::make_unique<avcosim::fmi::probe::ConformanceProbe>(); }
