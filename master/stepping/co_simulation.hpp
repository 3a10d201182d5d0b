// A system of FMUs ready to run on a fixed communication grid with Jacobi or Gauss-Seidel
// ordering (see algorithm.hpp), handing chosen variables to observers (observer.hpp).
//
// Everything the loop touches is resolved at construction: value references, input and output
// buffers, the source of each input, the stepping order and the recorded columns. The loop
// itself copies values, calls the units and hands the values to the observers: it allocates
// nothing and logs nothing.
// Inputs keep their start values through initialization; the first step uses the outputs the
// units have after initialization.
#pragma once

#include "master/stepping/algebraic_loops.hpp"
#include "master/stepping/algorithm.hpp"
#include "master/stepping/coupled_component.hpp"
#include "master/stepping/observer.hpp"
#include "master/stepping/time_grid.hpp"
#include "master/system/system_description.hpp"

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace avcosim::master {

struct RunOptions {
    Algorithm algorithm = Algorithm::Jacobi;
    // Variables to record, as column names. Empty: every variable with causality output, in
    // element order then model-variable order (String outputs are left out and noted).
    std::vector<std::string> recorded;
    // true: columns are "<component>.<variable>"; false (one component): plain variable names.
    bool prefixColumns = true;
    // Relative tolerance for fmi2SetupExperiment (toleranceDefined); none when empty.
    std::optional<double> tolerance{};
};

class CoSimulation {
public:
    // Loads, instantiates and parameterises every component and resolves the connections.
    // Throws std::runtime_error naming the component, connector or variable at fault.
    CoSimulation(const SystemDescription& system, RunOptions options);

    const std::vector<std::string>& columnNames() const { return columnNames_; }
    // Facts about the run worth telling the user: broken ordering cycles, algebraic loops and
    // how they are handled, unrecorded outputs.
    const std::vector<std::string>& notes() const { return notes_; }
    // One sentence per algebraic loop (also among the notes); empty when there is none.
    const std::vector<std::string>& algebraicLoops() const { return algebraicLoops_; }
    const importer::ModelDescription& description(std::size_t component) const {
        return components_.at(component).loaded().description();
    }
    // Names of the components in stepping order.
    std::vector<std::string> steppingOrder() const;

    // Initialises at the grid's start, steps to its stop time, hands every observer the
    // recorded values of each communication point (start included, in columnNames() order) and
    // terminates the units. On an error every observer's runEnded is called (what was observed
    // so far stays) and the error propagates.
    void run(const TimeGrid& grid, std::span<Observer* const> observers);

private:
    template <typename T>
    struct Column {
        std::size_t column;
        const T* value;
    };

    void connect(const SystemDescription& system);
    static std::size_t variableIndex(const CoupledComponent& c, const importer::ModelVariable& v);
    void reportAlgebraicLoops(const SystemDescription& system, const std::vector<VariableConnection>& links,
                              const std::vector<std::size_t>& delayed);
    void resolveRecorded(std::vector<std::string> names);
    void record(double time, std::span<Observer* const> observers);
    std::size_t componentIndex(const std::string& componentName, const std::string& context) const;
    // Splits "<component>.<variable>" (or a plain name without prefixColumns).
    std::pair<std::size_t, std::string> splitColumnName(const std::string& column) const;
    void initialize(const TimeGrid& grid);

    RunOptions options_;
    std::vector<CoupledComponent> components_;
    std::vector<std::size_t> order_;
    std::vector<std::string> columnNames_, notes_, algebraicLoops_;
    std::vector<Column<double>> realColumns_;
    std::vector<Column<int>> integerColumns_;
    std::vector<Column<bool>> booleanColumns_;
    std::vector<double> row_;
};

}  // namespace avcosim::master
