#include "master/stepping/step_order.hpp"

#include <algorithm>
#include <functional>

namespace avcosim::master {

namespace {

// A path from 'start' back to itself through components not yet placed, or empty.
std::vector<std::size_t> cycleThrough(std::size_t start, const std::vector<bool>& placed,
                                      const std::vector<ComponentLink>& links) {
    std::vector<std::size_t> path;
    std::vector<bool> visited(placed.size(), false);
    std::function<bool(std::size_t)> reachStart = [&](std::size_t node) {
        for (const auto& l : links) {
            if (l.from != node || placed[l.to]) continue;
            if (l.to == start) return true;
            if (visited[l.to]) continue;
            visited[l.to] = true;
            path.push_back(l.to);
            if (reachStart(l.to)) return true;
            path.pop_back();
        }
        return false;
    };
    path.push_back(start);
    if (!reachStart(start)) return {};
    path.push_back(start);
    return path;
}

}  // namespace

StepOrder gaussSeidelOrder(const std::vector<std::string>& names, const std::vector<ComponentLink>& links) {
    const std::size_t n = names.size();
    std::vector<bool> placed(n, false);
    StepOrder order;

    auto waitsOnUnplaced = [&](std::size_t c) {
        return std::any_of(links.begin(), links.end(),
                           [&](const ComponentLink& l) { return l.to == c && !placed[l.from]; });
    };
    auto place = [&](std::size_t c) {
        placed[c] = true;
        order.sequence.push_back(c);
    };

    while (order.sequence.size() < n) {
        bool progressed = false;
        for (std::size_t c = 0; c < n; ++c)
            if (!placed[c] && !waitsOnUnplaced(c)) {
                place(c);
                progressed = true;
                break;
            }
        if (progressed) continue;

        // Every remaining component waits on another: break the first cycle in element order.
        for (std::size_t c = 0; c < n; ++c) {
            if (placed[c]) continue;
            const auto cycle = cycleThrough(c, placed, links);
            if (cycle.empty()) continue;
            std::string text = "ordering cycle ";
            for (std::size_t i = 0; i < cycle.size(); ++i) text += (i ? " -> " : "") + names[cycle[i]];
            text += ": broken before " + names[c] + ", whose inputs from components stepped after it "
                    "take their values from the previous communication point";
            order.cycleReports.push_back(std::move(text));
            for (std::size_t i = 0; i < links.size(); ++i)
                if (links[i].to == c && !placed[links[i].from]) order.brokenLinks.push_back(i);
            place(c);
            break;
        }
    }
    return order;
}

}  // namespace avcosim::master
