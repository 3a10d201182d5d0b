#include "fmi/variable_rules.hpp"

#include <algorithm>
#include <set>

namespace avcosim::fmi {

std::string_view toString(Type type, FmiVersion version) {
    const bool fmi3 = version == FmiVersion::fmi3;
    switch (type) {
    case Type::Real: return fmi3 ? "Float64" : "Real";
    case Type::Integer: return fmi3 ? "Int32" : "Integer";
    case Type::Boolean: return "Boolean";
    case Type::String: return "String";
    }
    return "?";
}

std::string_view toString(Causality causality) {
    switch (causality) {
    case Causality::parameter: return "parameter";
    case Causality::calculatedParameter: return "calculatedParameter";
    case Causality::input: return "input";
    case Causality::output: return "output";
    case Causality::local: return "local";
    case Causality::independent: return "independent";
    }
    return "?";
}

std::string_view toString(Variability variability) {
    switch (variability) {
    case Variability::constant: return "constant";
    case Variability::fixed: return "fixed";
    case Variability::tunable: return "tunable";
    case Variability::discrete: return "discrete";
    case Variability::continuous: return "continuous";
    }
    return "?";
}

std::string_view toString(Initial initial) {
    switch (initial) {
    case Initial::none: return "";
    case Initial::exact: return "exact";
    case Initial::approx: return "approx";
    case Initial::calculated: return "calculated";
    }
    return "?";
}

namespace {

// The cells of the standard's causality x variability table, named as in the standard (A..G).
enum class Cell { illegal, A, B, C, D, E, F, G };

Cell cellOf(Causality c, Variability v) {
    using C = Causality;
    using V = Variability;
    switch (v) {
    case V::constant:
        return (c == C::output || c == C::local) ? Cell::A : Cell::illegal;
    case V::fixed:
    case V::tunable:
        if (c == C::parameter) return Cell::B;
        if (c == C::calculatedParameter) return Cell::C;
        if (c == C::local) return Cell::D;
        return Cell::illegal;
    case V::discrete:
    case V::continuous:
        if (c == C::input) return Cell::E;
        if (c == C::output || c == C::local) return Cell::F;
        if (c == C::independent && v == V::continuous) return Cell::G;
        return Cell::illegal;
    }
    return Cell::illegal;
}

bool initialAllowed(Cell cell, Initial initial) {
    switch (cell) {
    case Cell::A:
    case Cell::B: return initial == Initial::exact;
    case Cell::C:
    case Cell::D: return initial == Initial::calculated || initial == Initial::approx;
    case Cell::E:
    case Cell::G: return initial == Initial::none;
    case Cell::F: return initial != Initial::none;
    case Cell::illegal: return false;
    }
    return false;
}

Initial defaultInitial(Cell cell) {
    switch (cell) {
    case Cell::A:
    case Cell::B: return Initial::exact;
    case Cell::C:
    case Cell::D:
    case Cell::F: return Initial::calculated;
    default: return Initial::none;
    }
}

}  // namespace

Initial effectiveInitial(const VariableSpec& spec) {
    if (spec.initial != Initial::none) return spec.initial;
    return defaultInitial(cellOf(spec.causality, spec.variability));
}

bool hasStart(const VariableSpec& spec) {
    if (spec.causality == Causality::input) return true;
    const Initial initial = effectiveInitial(spec);
    return initial == Initial::exact || initial == Initial::approx;
}

void checkCombination(const Variable& variable) {
    const VariableSpec& s = variable.spec;
    const std::string where = "variable '" + s.name + "' (" + std::string(toString(variable.type)) + ", causality=" +
                              std::string(toString(s.causality)) + ", variability=" +
                              std::string(toString(s.variability)) + ")";
    const Cell cell = cellOf(s.causality, s.variability);
    if (cell == Cell::illegal)
        throw UnitError(where + ": this causality/variability combination is not allowed by FMI 2.0 §2.2.7");
    if (s.initial != Initial::none && !initialAllowed(cell, s.initial))
        throw UnitError(where + ": initial=\"" + std::string(toString(s.initial)) +
                        "\" is not allowed for this combination");
    if (variable.type != Type::Real && s.variability == Variability::continuous)
        throw UnitError(where + ": only Real variables may be continuous (declare discrete, fixed or tunable)");
    if (variable.type != Type::Real && !s.unit.empty())
        throw UnitError(where + ": a unit is only allowed on Real variables");
}

void checkRegistration(const UnitInfo& info, const Registry& registry) {
    std::string problems;
    const auto report = [&problems](const std::string& problem) { problems += "\n  " + problem; };
    std::set<std::string> names;
    const auto& variables = registry.variables();
    for (const Variable& v : variables) {
        if (v.spec.name.empty()) report("variable with value reference " + std::to_string(v.valueReference) + " has no name");
        if (!names.insert(v.spec.name).second) report("variable name '" + v.spec.name + "' is declared twice");
        try {
            checkCombination(v);
        } catch (const UnitError& e) {
            report(e.what());
        }
        if (!v.spec.unit.empty() &&
            std::none_of(info.units.begin(), info.units.end(),
                         [&](const UnitDefinition& u) { return u.name == v.spec.unit; }))
            report("variable '" + v.spec.name + "' uses unit '" + v.spec.unit + "' that UnitInfo::units does not define");
        if (!v.spec.dependsOn.empty() && v.spec.causality != Causality::output)
            report("variable '" + v.spec.name + "' lists dependsOn but is not an output");
        for (const std::string& dep : v.spec.dependsOn) {
            const auto it = std::find_if(variables.begin(), variables.end(),
                                         [&](const Variable& w) { return w.spec.name == dep; });
            if (it == variables.end() || it->spec.causality != Causality::input)
                report("output '" + v.spec.name + "' depends on '" + dep + "', which is not an input of this unit");
        }
    }
    std::set<std::string> categories;
    for (const std::string& c : info.logCategories)
        if (c.empty() || !categories.insert(c).second) report("log category '" + c + "' is empty or repeated");
    if (info.modelIdentifier.empty() || info.guid.empty() || info.modelName.empty())
        report("UnitInfo needs modelName, modelIdentifier and guid");
    if (!problems.empty())
        throw UnitError("invalid registration of unit '" + info.modelIdentifier + "':" + problems);
}

bool maySet(const VariableSpec& spec, Phase phase) {
    if (spec.variability == Variability::constant) return false;
    const bool isInput = spec.causality == Causality::input;
    const Initial initial = effectiveInitial(spec);
    switch (phase) {
    case Phase::instantiated:
        // Inputs carry a start value too, and importers set it before initialization.
        return isInput || initial == Initial::exact || initial == Initial::approx;
    case Phase::initializationMode:
        return isInput || initial == Initial::exact;
    case Phase::stepComplete:
        return isInput || (spec.causality == Causality::parameter && spec.variability == Variability::tunable);
    default:
        return false;
    }
}

std::vector<std::string> logCategories(const UnitInfo& info) {
    std::vector<std::string> all = {"logEvents",      "logStatusWarning", "logStatusDiscard",
                                    "logStatusError", "logStatusFatal",   "logAll"};
    for (const std::string& c : info.logCategories)
        if (std::find(all.begin(), all.end(), c) == all.end()) all.push_back(c);
    return all;
}

Registry exposedVariables(Unit& unit, FmiVersion version, double& time) {
    Registry registry;
    unit.declare(registry);
    if (version != FmiVersion::fmi3) return registry;
    registry.real(time, {.name = "time",
                         .causality = Causality::independent,
                         .variability = Variability::continuous,
                         .initial = Initial::none,
                         .unit = {},
                         .description = "simulation time (the independent variable)",
                         .dependsOn = {}});
    return registry;
}

}  // namespace avcosim::fmi
