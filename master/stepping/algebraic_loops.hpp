// Algebraic loops of a system: cycles of connections closed through direct feedthrough, where
// an output at a communication point depends on an input at the same point (ModelStructure
// dependencies). A cycle of components is not an algebraic loop by itself: when one unit on it
// has no feedthrough along the cycle (a state in between), the cycle only orders the steps.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

namespace avcosim::master {

struct VariableConnection {
    std::size_t fromComponent, fromOutput;  // output: index into the component's model variables
    std::size_t toComponent, toInput;       // input: index into the component's model variables
};

// One loop: the indices (into the connections given) of every connection on it, ascending. A
// group of loops sharing connections is reported as one.
using AlgebraicLoop = std::vector<std::size_t>;

// feedsThrough(component, output, input): whether that output depends directly on that input.
// Defined here (inline) so that it needs no build change where the master's sources are listed.
inline std::vector<AlgebraicLoop> findAlgebraicLoops(
    const std::vector<VariableConnection>& connections,
    const std::function<bool(std::size_t component, std::size_t output, std::size_t input)>& feedsThrough) {
    // Nodes are connections; a -> b when the input a drives reaches, inside its unit, the output
    // that b carries. Systems have tens of connections: a transitive closure is plenty.
    const std::size_t n = connections.size();
    std::vector<std::vector<bool>> reaches(n, std::vector<bool>(n, false));
    for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = 0; b < n; ++b)
            reaches[a][b] = connections[a].toComponent == connections[b].fromComponent &&
                            feedsThrough(connections[b].fromComponent, connections[b].fromOutput, connections[a].toInput);
    for (std::size_t k = 0; k < n; ++k)
        for (std::size_t a = 0; a < n; ++a)
            if (reaches[a][k])
                for (std::size_t b = 0; b < n; ++b)
                    if (reaches[k][b]) reaches[a][b] = true;

    std::vector<AlgebraicLoop> loops;
    std::vector<bool> assigned(n, false);
    for (std::size_t a = 0; a < n; ++a) {
        if (assigned[a] || !reaches[a][a]) continue;
        AlgebraicLoop loop;
        for (std::size_t b = a; b < n; ++b)
            if (reaches[a][b] && reaches[b][a]) {
                loop.push_back(b);
                assigned[b] = true;
            }
        loops.push_back(std::move(loop));
    }
    return loops;
}

}  // namespace avcosim::master
