#include "stepping/coupled_component.hpp"

#include <cmath>
#include <stdexcept>

namespace avcosim::master {

CoupledComponent::CoupledComponent(LoadedComponent loaded) : loaded_(std::move(loaded)) {
    const std::size_t variables = loaded_.description().variables.size();
    reals_.values.reserve(variables);
    integers_.values.reserve(variables);
    booleans_.values.reserve(variables);
}

template <typename T>
const T* CoupledComponent::slot(ValueBlock<T>& block, unsigned ref) {
    return &block.values[block.indexOf(ref)];
}

template <typename T>
void CoupledComponent::connect(InputBlock<T>& inputs, unsigned ref, const T* source) {
    inputs.block.indexOf(ref);
    inputs.sources.push_back(source);
}

void CoupledComponent::pushInputs() {
    auto& in = instance();
    if (!realInputs_.sources.empty()) {
        realInputs_.gather();
        in.setReal(realInputs_.block.refs, realInputs_.block.values);
    }
    if (!integerInputs_.sources.empty()) {
        integerInputs_.gather();
        in.setInteger(integerInputs_.block.refs, integerInputs_.block.values);
    }
    if (!booleanInputs_.sources.empty()) {
        booleanInputs_.gather();
        in.setBoolean(booleanInputs_.block.refs, booleanInputs_.block.values);
    }
}

void CoupledComponent::pullObserved(double time) {
    auto& in = instance();
    if (!reals_.refs.empty()) {
        in.getReal(reals_.refs, reals_.values);
        for (std::size_t i = 0; i < reals_.values.size(); ++i)
            if (!std::isfinite(reals_.values[i])) {
                const importer::ModelVariable* v = nullptr;
                for (const auto& candidate : loaded_.description().variables)
                    if (candidate.type == importer::VarType::Real && candidate.valueReference == reals_.refs[i])
                        v = &candidate;
                throw std::runtime_error("component '" + loaded_.name + "': variable '" +
                                         (v ? v->name : std::to_string(reals_.refs[i])) + "' is " +
                                         std::to_string(reals_.values[i]) + " at t = " + std::to_string(time));
            }
    }
    if (!integers_.refs.empty()) in.getInteger(integers_.refs, integers_.values);
    if (!booleans_.refs.empty()) in.getBoolean(booleans_.refs, booleans_.values);
}

}  // namespace avcosim::master
