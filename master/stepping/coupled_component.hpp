// A loaded component as the step loop sees it: the inputs it receives, grouped by type, and the
// variables read from it after each step (connection sources and recorded variables).
#pragma once

#include "master/stepping/value_block.hpp"
#include "master/stepping/loaded_component.hpp"

namespace avcosim::master {

class CoupledComponent {
public:
    // Sizes every block for all the unit's variables: addresses from observe*() never move.
    explicit CoupledComponent(LoadedComponent loaded);

    const LoadedComponent& loaded() const { return loaded_; }
    importer::Instance& instance() { return *loaded_.instance; }

    // Setup: where the value of a variable of this component will be after each read.
    const double* observeReal(unsigned ref) { return slot(reals_, ref); }
    const int* observeInteger(unsigned ref) { return slot(integers_, ref); }
    const bool* observeBoolean(unsigned ref) { return slot(booleans_, ref); }
    // Setup: the input ref takes the value at source before each step.
    void connectReal(unsigned ref, const double* source) { connect(realInputs_, ref, source); }
    void connectInteger(unsigned ref, const int* source) { connect(integerInputs_, ref, source); }
    void connectBoolean(unsigned ref, const bool* source) { connect(booleanInputs_, ref, source); }

    // Loop: copy the connected sources into the inputs and set them.
    void pushInputs();
    // Loop: read every observed variable; a NaN or infinite Real is an error naming the variable.
    void pullObserved(double time);

private:
    template <typename T>
    static const T* slot(ValueBlock<T>& block, unsigned ref) {
        return block.at(block.indexOf(ref));
    }
    template <typename T>
    static void connect(InputBlock<T>& inputs, unsigned ref, const T* source) {
        inputs.block.indexOf(ref);
        inputs.sources.push_back(source);
    }

    [[noreturn]] void reportNonFinite(unsigned ref, double value, double time) const;

    LoadedComponent loaded_;
    ValueBlock<double> reals_;
    ValueBlock<int> integers_;
    ValueBlock<bool> booleans_;
    InputBlock<double> realInputs_;
    InputBlock<int> integerInputs_;
    InputBlock<bool> booleanInputs_;
};

}  // namespace avcosim::master
