#include "master/stepping/co_simulation.hpp"

#include "master/stepping/algebraic_loops.hpp"
#include "master/stepping/step_order.hpp"
#include "master/stepping/loaded_component.hpp"

#include <algorithm>
#include <numeric>
#include <set>
#include <stdexcept>

namespace avcosim::master {

namespace {

using importer::VarType;

// Integer and Enumeration travel through fmi2GetInteger/fmi2SetInteger alike.
enum class Channel { Real, Integer, Boolean, None };

Channel channelOf(VarType type) {
    switch (type) {
        case VarType::Real: return Channel::Real;
        case VarType::Integer:
        case VarType::Enumeration: return Channel::Integer;
        case VarType::Boolean: return Channel::Boolean;
        case VarType::String: return Channel::None;
    }
    return Channel::None;
}

void requireDeclared(const SsdComponent& component, const std::string& connector, const std::string& context) {
    if (!component.connectors.empty() && !component.findConnector(connector))
        throw std::runtime_error(context + ": component '" + component.name + "' declares no connector '" +
                                 connector + "'");
}

}  // namespace

CoSimulation::CoSimulation(const SystemDescription& system, RunOptions options) : options_(std::move(options)) {
    if (!options_.prefixColumns && system.components.size() != 1)
        throw std::logic_error("plain column names need a system of one component");
    for (auto& loaded : loadComponents(system)) components_.emplace_back(std::move(loaded));
    connect(system);
    resolveRecorded(options_.recorded);
    row_.assign(columnNames_.size(), 0.0);
}

std::size_t CoSimulation::componentIndex(const std::string& componentName, const std::string& context) const {
    for (std::size_t i = 0; i < components_.size(); ++i)
        if (components_[i].loaded().name == componentName) return i;
    throw std::runtime_error(context + ": no component named '" + componentName + "'");
}

void CoSimulation::connect(const SystemDescription& system) {
    std::vector<ComponentLink> links;
    std::vector<VariableConnection> variableLinks;
    std::set<std::pair<std::size_t, std::string>> drivenInputs;
    for (const auto& k : system.connections) {
        const std::string context = "connection " + k.text();
        const std::size_t from = componentIndex(k.startElement, context);
        const std::size_t to = componentIndex(k.endElement, context);
        requireDeclared(system.components[from], k.startConnector, context);
        requireDeclared(system.components[to], k.endConnector, context);
        CoupledComponent& source = components_[from];
        CoupledComponent& target = components_[to];
        const auto& out = source.loaded().variable(k.startConnector, context);
        const auto& in = target.loaded().variable(k.endConnector, context);
        if (out.causality != "output")
            throw std::runtime_error(context + ": " + k.startElement + "." + out.name + " is not an output");
        if (in.causality != "input")
            throw std::runtime_error(context + ": " + k.endElement + "." + in.name + " is not an input");
        if (out.type != in.type)
            throw std::runtime_error(context + ": types differ (" + ssdTypeName(ssdTypeOf(out.type)) + " -> " +
                                     ssdTypeName(ssdTypeOf(in.type)) + ")");
        if (!drivenInputs.emplace(to, in.name).second)
            throw std::runtime_error(context + ": input " + k.endElement + "." + in.name +
                                     " is already driven by another connection");
        switch (channelOf(in.type)) {
            case Channel::Real: target.connectReal(in.valueReference, source.observeReal(out.valueReference)); break;
            case Channel::Integer:
                target.connectInteger(in.valueReference, source.observeInteger(out.valueReference));
                break;
            case Channel::Boolean:
                target.connectBoolean(in.valueReference, source.observeBoolean(out.valueReference));
                break;
            case Channel::None: throw std::runtime_error(context + ": String connections are not supported");
        }
        links.push_back({from, to});
        variableLinks.push_back({from, variableIndex(source, out), to, variableIndex(target, in)});
    }

    std::vector<std::size_t> delayed;  // connections whose input takes the previous point's value

    if (options_.algorithm == Algorithm::Jacobi) {
        order_.resize(components_.size());
        std::iota(order_.begin(), order_.end(), std::size_t{0});
    } else {
        std::vector<std::string> names;
        for (const auto& c : components_) names.push_back(c.loaded().name);
        StepOrder order = gaussSeidelOrder(names, links);
        order_ = std::move(order.sequence);
        for (auto& report : order.cycleReports) notes_.push_back(std::move(report));
        delayed = std::move(order.brokenLinks);
    }
    reportAlgebraicLoops(system, variableLinks, delayed);
}

std::size_t CoSimulation::variableIndex(const CoupledComponent& c, const importer::ModelVariable& v) {
    return static_cast<std::size_t>(&v - c.loaded().description().variables.data());
}

void CoSimulation::reportAlgebraicLoops(const SystemDescription& system, const std::vector<VariableConnection>& links,
                                        const std::vector<std::size_t>& delayed) {
    const auto loops = findAlgebraicLoops(links, [&](std::size_t c, std::size_t output, std::size_t input) {
        const auto& md = components_[c].loaded().description();
        return md.dependsDirectly(md.variables[output], input);
    });
    for (const AlgebraicLoop& loop : loops) {
        std::string text = "algebraic loop (direct feedthrough all round, from the units' ModelStructure): ";
        std::string delayedHere;
        for (std::size_t i = 0; i < loop.size(); ++i) {
            const std::string connection = system.connections[loop[i]].text();
            text += (i ? ", " : "") + connection;
            if (std::find(delayed.begin(), delayed.end(), loop[i]) != delayed.end())
                delayedHere += (delayedHere.empty() ? "" : ", ") + connection;
        }
        if (options_.algorithm == Algorithm::Jacobi)
            text += ". Jacobi never solves a loop within a communication point: every connection, these included, "
                    "hands on the previous point's value (one step of delay)";
        else
            text += ". Gauss-Seidel does not iterate: it breaks the loop with a one-step delay at " + delayedHere +
                    " (that input takes the previous communication point's value)";
        algebraicLoops_.push_back(text);
        notes_.push_back(std::move(text));
    }
    if (loops.empty() && options_.algorithm == Algorithm::GaussSeidel && !delayed.empty())
        notes_.push_back("no algebraic loop: every cycle passes through a unit whose outputs on it do not depend "
                         "directly on its inputs on it, so its delayed connection only shifts the coupling by a step");
}

std::pair<std::size_t, std::string> CoSimulation::splitColumnName(const std::string& column) const {
    if (!options_.prefixColumns) return {0, column};
    for (std::size_t i = 0; i < components_.size(); ++i) {
        const std::string& prefix = components_[i].loaded().name;
        if (column.size() > prefix.size() && column.compare(0, prefix.size(), prefix) == 0 &&
            column[prefix.size()] == '.')
            return {i, column.substr(prefix.size() + 1)};
    }
    throw std::runtime_error("recorded variable '" + column + "' does not start with a component name and '.'");
}

void CoSimulation::resolveRecorded(std::vector<std::string> names) {
    if (names.empty()) {
        for (const auto& c : components_)
            for (const auto& v : c.loaded().description().variables) {
                if (v.causality != "output") continue;
                const std::string column = options_.prefixColumns ? c.loaded().name + "." + v.name : v.name;
                if (channelOf(v.type) == Channel::None)
                    notes_.push_back("String output " + column + " is not recorded");
                else
                    names.push_back(column);
            }
    }
    for (const auto& column : names) {
        const auto [index, variableName] = splitColumnName(column);
        CoupledComponent& c = components_[index];
        const auto& v = c.loaded().variable(variableName, "recorded variable '" + column + "'");
        const std::size_t position = columnNames_.size();
        switch (channelOf(v.type)) {
            case Channel::Real: realColumns_.push_back({position, c.observeReal(v.valueReference)}); break;
            case Channel::Integer: integerColumns_.push_back({position, c.observeInteger(v.valueReference)}); break;
            case Channel::Boolean: booleanColumns_.push_back({position, c.observeBoolean(v.valueReference)}); break;
            case Channel::None:
                throw std::runtime_error("recorded variable '" + column + "' is a String: only numbers go to CSV");
        }
        columnNames_.push_back(column);
    }
}

std::vector<std::string> CoSimulation::steppingOrder() const {
    std::vector<std::string> names;
    for (std::size_t i : order_) names.push_back(components_[i].loaded().name);
    return names;
}

void CoSimulation::initialize(const TimeGrid& grid) {
    for (auto& c : components_) c.instance().setupExperiment(grid.startTime(), grid.stopTime(), options_.tolerance);
    for (auto& c : components_) c.instance().enterInitializationMode();
    for (auto& c : components_) c.instance().exitInitializationMode();
    for (auto& c : components_) c.pullObserved(grid.startTime());
}

void CoSimulation::record(double time, std::span<Observer* const> observers) {
    for (const auto& column : realColumns_) row_[column.column] = *column.value;
    for (const auto& column : integerColumns_) row_[column.column] = static_cast<double>(*column.value);
    for (const auto& column : booleanColumns_) row_[column.column] = *column.value ? 1.0 : 0.0;
    for (Observer* observer : observers) observer->pointObserved(time, row_);
}

void CoSimulation::run(const TimeGrid& grid, std::span<Observer* const> observers) {
    const auto endRun = [&] {
        for (Observer* observer : observers) observer->runEnded();
    };
    try {
        for (Observer* observer : observers) observer->runStarting(columnNames_, grid.steps() + 1);
        initialize(grid);
        record(grid.startTime(), observers);
        for (std::int64_t n = 0; n < grid.steps(); ++n) {
            const double t = grid.time(n);
            const double h = grid.stepLength(n);
            const double next = grid.time(n + 1);
            if (options_.algorithm == Algorithm::Jacobi) {
                for (auto& c : components_) c.pushInputs();
                for (auto& c : components_) c.instance().doStep(t, h);
                for (auto& c : components_) c.pullObserved(next);
            } else {
                for (std::size_t i : order_) {
                    CoupledComponent& c = components_[i];
                    c.pushInputs();
                    c.instance().doStep(t, h);
                    c.pullObserved(next);
                }
            }
            record(next, observers);
        }
        for (auto& c : components_) c.instance().terminate();
    } catch (...) {
        endRun();
        throw;
    }
    endRun();
}

}  // namespace avcosim::master
