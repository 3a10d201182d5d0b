// Values of one FMI type exchanged with one instance in a single get or set call. The value
// references and buffers are sized before the run; the step loop only fills and copies them.
#pragma once

#include <cstddef>
#include <vector>

namespace avcosim::master {

template <typename T>
struct ValueBlock {
    std::vector<unsigned> refs;
    std::vector<T> values;

    // Index of ref in this block, adding it when new (setup only).
    std::size_t indexOf(unsigned ref) {
        for (std::size_t i = 0; i < refs.size(); ++i)
            if (refs[i] == ref) return i;
        refs.push_back(ref);
        values.push_back(T{});
        return refs.size() - 1;
    }
};

// Inputs of one type, each copied from a source value (an output of another component).
template <typename T>
struct InputBlock {
    ValueBlock<T> block;
    std::vector<const T*> sources;  // one per ref; point into other components' observed blocks

    void gather() {
        for (std::size_t i = 0; i < sources.size(); ++i) block.values[i] = *sources[i];
    }
};

}  // namespace avcosim::master
