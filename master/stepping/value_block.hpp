// Values of one FMI type exchanged with one instance in a single get or set call. Storage is
// sized once for the most values the block can hold (the unit's variable count), so that the
// address of a value never moves and the step loop only fills and copies.
#pragma once

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <span>
#include <vector>

namespace avcosim::master {

template <typename T>
class ValueBlock {
public:
    explicit ValueBlock(std::size_t capacity) : values_(std::make_unique<T[]>(capacity)), capacity_(capacity) {}

    // Setup: index of ref in this block, adding it when new.
    std::size_t indexOf(unsigned ref) {
        for (std::size_t i = 0; i < refs_.size(); ++i)
            if (refs_[i] == ref) return i;
        if (refs_.size() == capacity_) throw std::logic_error("value block is full");
        refs_.push_back(ref);
        return refs_.size() - 1;
    }
    bool empty() const { return refs_.empty(); }
    std::span<const unsigned> refs() const { return refs_; }
    std::span<T> values() { return {values_.get(), refs_.size()}; }
    const T* at(std::size_t index) const { return &values_[index]; }

private:
    std::vector<unsigned> refs_;
    std::unique_ptr<T[]> values_;
    std::size_t capacity_;
};

// Inputs of one type, each copied from a source value (an output of another component).
template <typename T>
struct InputBlock {
    explicit InputBlock(std::size_t capacity) : block(capacity) {}

    ValueBlock<T> block;
    std::vector<const T*> sources;  // by index; point into other components' observed blocks

    void gather() {
        auto values = block.values();
        for (std::size_t i = 0; i < sources.size(); ++i) values[i] = *sources[i];
    }
};

}  // namespace avcosim::master
