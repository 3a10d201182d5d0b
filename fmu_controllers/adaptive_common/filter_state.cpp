#include "fmu_controllers/adaptive_common/filter_state.hpp"

#include <algorithm>
#include <sstream>

namespace avcosim::controllers {

using fmi::StateReader;
using fmi::StateWriter;
using fmi::UnitError;

namespace {

void saveLine(StateWriter& out, const adaptive::TappedDelayLine& line) {
    out.value(std::uint64_t(line.head()));
    out.doubles({line.storage().begin(), line.storage().end()});
}

void loadLine(StateReader& in, adaptive::TappedDelayLine& line) {
    std::uint64_t head = 0;
    std::vector<double> storage;
    in.value(head);
    in.doubles(storage);
    try {
        line.restore(storage, std::size_t(head));
    } catch (const std::invalid_argument& e) {
        throw UnitError(std::string("FMU state does not fit this configuration: ") + e.what());
    }
}

void saveWeights(StateWriter& out, std::span<const double> weights) { out.doubles({weights.begin(), weights.end()}); }

// Reads saved weights into a vector of the filter's own size; `apply` installs them.
template <class Apply>
void loadWeights(StateReader& in, std::size_t expected, Apply&& apply) {
    std::vector<double> weights;
    in.doubles(weights);
    if (weights.size() != expected)
        throw UnitError("FMU state holds " + std::to_string(weights.size()) + " weights, the filter has " +
                        std::to_string(expected));
    apply(weights);
}

void saveRegressors(StateWriter& out, const adaptive::FilteredReference& r) {
    saveLine(out, r.referenceLine());
    saveLine(out, r.filteredLine());
    saveLine(out, r.secondaryPathLine());
}

void loadRegressors(StateReader& in, adaptive::FilteredReference& r) {
    loadLine(in, r.referenceLine());
    loadLine(in, r.filteredLine());
    loadLine(in, r.secondaryPathLine());
}

void saveTransform(StateWriter& out, const adaptive::SlidingDft& transform) {
    saveLine(out, transform.samples());
    saveWeights(out, transform.features());
}

void loadTransform(StateReader& in, adaptive::SlidingDft& transform) {
    loadLine(in, transform.samples());
    const auto features = transform.mutableFeatures();
    loadWeights(in, features.size(), [&](const std::vector<double>& f) { std::copy(f.begin(), f.end(), features.begin()); });
}

// The fast RLS beyond its weights: predictors, gain, energies, conversion factor, the history
// term of its start, the update count and the input line.
void saveFastRls(StateWriter& out, const adaptive::FastRls& filter) {
    const auto& s = filter.state();
    for (const auto* v : {&s.forward, &s.backward, &s.gain, &s.history, &s.historyGain}) saveWeights(out, *v);
    out.value(s.forwardEnergy);
    out.value(s.backwardEnergy);
    out.value(s.conversion);
    out.value(s.historyWeight);
    out.value(s.updates);
    saveLine(out, filter.inputLine());
}

void loadFastRls(StateReader& in, adaptive::FastRls& filter) {
    auto& s = filter.state();
    for (auto* v : {&s.forward, &s.backward, &s.gain, &s.history, &s.historyGain})
        loadWeights(in, v->size(), [&](const std::vector<double>& saved) { *v = saved; });
    in.value(s.forwardEnergy);
    in.value(s.backwardEnergy);
    in.value(s.conversion);
    in.value(s.historyWeight);
    in.value(s.updates);
    // What the recursions divide by or take as a weight must be in its exact range.
    if (!(s.forwardEnergy > 0.0 && s.backwardEnergy > 0.0 && s.conversion > 0.0 && s.conversion <= 1.0 &&
          s.historyWeight >= 0.0 && s.historyWeight <= 1.0))
        throw UnitError("FMU state does not fit this configuration: fast RLS energies, conversion factor or history "
                        "weight out of range");
    loadLine(in, filter.inputLine());
}

}  // namespace

void saveFilter(StateWriter& out, const adaptive::Nlms& filter) {
    saveWeights(out, filter.weights());
    saveLine(out, filter.delayLine());
}

void loadFilter(StateReader& in, adaptive::Nlms& filter) {
    filter.reset();
    loadWeights(in, filter.length(), [&](const std::vector<double>& w) { filter.setWeights(w); });
    loadLine(in, filter.delayLine());
}

void saveFilter(StateWriter& out, const adaptive::FxLms& filter) {
    saveWeights(out, filter.weights());
    saveRegressors(out, filter.regressors());
}

void loadFilter(StateReader& in, adaptive::FxLms& filter) {
    filter.reset();
    loadWeights(in, filter.length(), [&](const std::vector<double>& w) { filter.setWeights(w); });
    loadRegressors(in, filter.regressors());
}

void saveFilter(StateWriter& out, const adaptive::FeedbackFxLms& filter) {
    saveFilter(out, filter.fxlms());
    saveLine(out, filter.controlPath().controlHistory());
}

void loadFilter(StateReader& in, adaptive::FeedbackFxLms& filter) {
    filter.reset();
    loadFilter(in, filter.fxlms());
    loadLine(in, filter.controlPath().controlHistory());
}

void saveFilter(StateWriter& out, const adaptive::TransformDomainFxLms& filter) {
    saveWeights(out, filter.weights());
    saveWeights(out, filter.binPowers());
    out.value(filter.powerWeightSum());
    saveTransform(out, filter.referenceTransform());
    saveTransform(out, filter.filteredTransform());
    saveLine(out, filter.secondaryPathFilter().delayLine());
    saveLine(out, filter.controlPath().controlHistory());
    if (const auto* coupling = filter.coupling()) saveLine(out, coupling->couplingPath().controlHistory());
}

void loadFilter(StateReader& in, adaptive::TransformDomainFxLms& filter) {
    filter.reset();
    loadWeights(in, filter.length(), [&](const std::vector<double>& w) { filter.weightVector() = w; });
    loadWeights(in, filter.binPowers().size(), [&](const std::vector<double>& p) { filter.binPowers() = p; });
    in.value(filter.powerWeightSum());
    // Averages of squares, and the sum of the averaging weights: none of them negative.
    const auto& powers = filter.binPowers();
    if (filter.powerWeightSum() < 0.0 || std::any_of(powers.begin(), powers.end(), [](double p) { return p < 0.0; }))
        throw UnitError("FMU state: a bin power or the power weight sum is negative");
    loadTransform(in, filter.referenceTransform());
    loadTransform(in, filter.filteredTransform());
    loadLine(in, filter.secondaryPathFilter().delayLine());
    loadLine(in, filter.controlPath().controlHistory());
    if (auto* coupling = filter.coupling()) loadLine(in, coupling->couplingPath().controlHistory());
}

void saveFilter(StateWriter& out, const adaptive::FeedbackTransformDomainFxLms& filter) {
    saveFilter(out, filter.filter());
}

void loadFilter(StateReader& in, adaptive::FeedbackTransformDomainFxLms& filter) {
    filter.reset();
    loadFilter(in, filter.filter());
}

void saveFilter(StateWriter& out, const adaptive::RlsFeedforward& filter) {
    saveWeights(out, filter.weights());
    if (const auto* squareRoot = filter.squareRootFilter()) {
        const auto& root = squareRoot->covarianceRoot();
        saveWeights(out, {root.data(), std::size_t(root.size())});
    } else {
        saveFastRls(out, *filter.fastFilter());
    }
    saveRegressors(out, filter.regressors());
    saveLine(out, filter.secondaryPath().controlHistory());
    if (const auto* coupling = filter.coupling()) saveLine(out, coupling->couplingPath().controlHistory());
}

void loadFilter(StateReader& in, adaptive::RlsFeedforward& filter) {
    filter.reset();
    if (auto* rls = filter.squareRootFilter()) {
        loadWeights(in, rls->order(), [&](const std::vector<double>& w) {
            rls->weightVector() = Eigen::Map<const Eigen::VectorXd>(w.data(), Eigen::Index(w.size()));
        });
        auto& root = rls->covarianceRoot();
        loadWeights(in, std::size_t(root.size()), [&](const std::vector<double>& s) {
            root = Eigen::Map<const Eigen::MatrixXd>(s.data(), root.rows(), root.cols());
        });
    } else {
        auto& fast = *filter.fastFilter();
        loadWeights(in, fast.order(), [&](const std::vector<double>& w) { fast.state().weights = w; });
        loadFastRls(in, fast);
    }
    loadRegressors(in, filter.regressors());
    loadLine(in, filter.secondaryPath().controlHistory());
    if (auto* coupling = filter.coupling()) loadLine(in, coupling->couplingPath().controlHistory());
}

void saveRandom(StateWriter& out, const std::mt19937& generator, const std::normal_distribution<double>& noise) {
    std::ostringstream text;
    text << generator << ' ' << noise;
    out.text(text.str());
}

void loadRandom(StateReader& in, std::mt19937& generator, std::normal_distribution<double>& noise) {
    std::string saved;
    in.text(saved);
    std::istringstream text(saved);
    std::mt19937 savedGenerator;
    std::normal_distribution<double> savedNoise;
    text >> savedGenerator >> savedNoise;
    if (!text) throw UnitError("FMU state: the excitation generator's state cannot be read");
    if (savedNoise.param() != noise.param())
        throw UnitError("FMU state: the excitation was saved with mean " + std::to_string(savedNoise.mean()) +
                        " and std " + std::to_string(savedNoise.stddev()) + ", this unit draws mean " +
                        std::to_string(noise.mean()) + " and std " + std::to_string(noise.stddev()));
    generator = savedGenerator;
    noise = savedNoise;
}

}  // namespace avcosim::controllers
