// The Gauss-Seidel order of the components, from the connection graph.
//
// Components step after the components feeding them. When the remaining components all wait
// on one another (a cycle), the cycle is broken before the component that comes first in the
// system's element order among those on a cycle: that component steps next, and the inputs it
// takes from components not yet stepped carry the previous communication point's values.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace avcosim::master {

struct ComponentLink {
    std::size_t from, to;  // component indices: an output of 'from' feeds an input of 'to'
};

struct StepOrder {
    std::vector<std::size_t> sequence;       // component indices in stepping order
    std::vector<std::size_t> brokenLinks;    // indices into the links that stay one step delayed
    std::vector<std::string> cycleReports;   // one sentence per broken cycle
};

// names: one per component, for the reports. Links to a component itself count as a cycle.
StepOrder gaussSeidelOrder(const std::vector<std::string>& names, const std::vector<ComponentLink>& links);

}  // namespace avcosim::master
