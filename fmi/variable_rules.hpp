// The standard's rules for variables (FMI 2.0 §2.2.7, FMI 3.0 §2.4.7.4): legal
// causality/variability/initial combinations, the default of `initial`, which variables carry a
// start value, and which may be set in which state. The two versions agree on every combination
// a unit can register (FMI 3.0 only adds structural parameters and, for inputs, the implied
// initial="exact"). Used by the export layer and the model-description writers alike.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "fmi/call_state.hpp"
#include "fmi/unit.hpp"

namespace avcosim::fmi {

// The type's element name: Real / Integer (FMI 2.0) or Float64 / Int32 (FMI 3.0).
std::string_view toString(Type type, FmiVersion version = FmiVersion::fmi2);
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

// The variables an instance exposes in `version`: the unit's own and, in FMI 3.0, which requires
// exactly one independent variable (§2.4.7.4), "time" after them, bound to `time`, so that both
// versions share every other value reference. A unit never declares "time" itself.
Registry exposedVariables(Unit& unit, FmiVersion version, double& time);

}  // namespace avcosim::fmi
