// The standard's rules for variables (FMI 2.0 §2.2.7): legal causality/variability/initial
// combinations, the default of `initial`, which variables carry a start value, and which may be
// set in which state. Used by the export layer and the model-description writer alike.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "avcosim/fmi/call_state.hpp"
#include "avcosim/fmi/unit.hpp"

namespace avcosim::fmi {

std::string_view toString(Type type);
std::string_view toString(Causality causality);
std::string_view toString(Variability variability);
std::string_view toString(Initial initial);  // "" for Initial::none

// The initial attribute in force: the one declared, or the standard's default for the
// causality/variability combination (Initial::none for inputs and the independent variable).
Initial effectiveInitial(const VariableSpec& spec);

// Whether the description states a start value for the variable.
bool hasStart(const VariableSpec& spec);

// Throws UnitError naming the variable if its causality/variability/initial combination is not
// allowed, a non-Real variable is continuous, or a unit is given for a non-Real.
void checkCombination(const Variable& variable);

// Checks a whole registration: names unique and non-empty, every combination legal, units
// declared in UnitInfo::units, dependsOn naming inputs and used only on outputs. Throws UnitError
// listing every problem found.
void checkRegistration(const UnitInfo& info, const Registry& registry);

// Whether fmi2Set* may change the variable while the instance is in `phase`.
bool maySet(const VariableSpec& spec, Phase phase);

// The log categories an instance knows: the standard's recommended ones, then the unit's own.
std::vector<std::string> logCategories(const UnitInfo& info);

}  // namespace avcosim::fmi
