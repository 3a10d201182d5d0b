#include "master/stepping/coupled_component.hpp"

#include <cmath>
#include <stdexcept>

namespace avcosim::master {

CoupledComponent::CoupledComponent(LoadedComponent loaded)
    : loaded_(std::move(loaded)),
      reals_(loaded_.description().variables.size()),
      integers_(loaded_.description().variables.size()),
      booleans_(loaded_.description().variables.size()),
      realInputs_(loaded_.description().variables.size()),
      integerInputs_(loaded_.description().variables.size()),
      booleanInputs_(loaded_.description().variables.size()) {}

void CoupledComponent::pushInputs() {
    auto& in = instance();
    if (!realInputs_.sources.empty()) {
        realInputs_.gather();
        in.setReal(realInputs_.block.refs(), realInputs_.block.values());
    }
    if (!integerInputs_.sources.empty()) {
        integerInputs_.gather();
        in.setInteger(integerInputs_.block.refs(), integerInputs_.block.values());
    }
    if (!booleanInputs_.sources.empty()) {
        booleanInputs_.gather();
        in.setBoolean(booleanInputs_.block.refs(), booleanInputs_.block.values());
    }
}

void CoupledComponent::pullObserved(double time) {
    auto& in = instance();
    if (!reals_.empty()) {
        const auto values = reals_.values();
        in.getReal(reals_.refs(), values);
        for (std::size_t i = 0; i < values.size(); ++i)
            if (!std::isfinite(values[i])) reportNonFinite(reals_.refs()[i], values[i], time);
    }
    if (!integers_.empty()) in.getInteger(integers_.refs(), integers_.values());
    if (!booleans_.empty()) in.getBoolean(booleans_.refs(), booleans_.values());
}

void CoupledComponent::reportNonFinite(unsigned ref, double value, double time) const {
    std::string name = "with value reference " + std::to_string(ref);
    for (const auto& v : loaded_.description().variables)
        if (v.type == importer::VarType::Real && v.valueReference == ref) name = "'" + v.name + "'";
    throw std::runtime_error("component '" + loaded_.name + "': Real variable " + name + " is " +
                             std::to_string(value) + " at t = " + std::to_string(time));
}

}  // namespace avcosim::master
