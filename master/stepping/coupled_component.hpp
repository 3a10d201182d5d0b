// A loaded component as the step loop sees it: the inputs it receives, grouped by type, and the
// variables read from it after each step (connection sources and recorded variables).
#pragma once

#include "stepping/value_block.hpp"
#include "system/loaded_component.hpp"

namespace avcosim::master {

class CoupledComponent {
public:
    // Reserves room for every variable of the unit in the observed blocks, so that addresses
    // handed out by observe*() never move.
    explicit CoupledComponent(LoadedComponent loaded);

    const LoadedComponent& loaded() const { return loaded_; }
    importer::Instance& instance() { return *loaded_.instance; }

    // Setup: where the value of a variable of this component will be after each read.
    const double* observeReal(unsigned ref) { return slot(reals_, ref); }
    const int* observeInteger(unsigned ref) { return slot(integers_, ref); }
    const int* observeBoolean(unsigned ref) { return slot(booleans_, ref); }
    // Setup: the input ref takes the value at source before each step.
    void connectReal(unsigned ref, const double* source) { connect(realInputs_, ref, source); }
    void connectInteger(unsigned ref, const int* source) { connect(integerInputs_, ref, source); }
    void connectBoolean(unsigned ref, const int* source) { connect(booleanInputs_, ref, source); }

    // Loop: copy the connected sources into the inputs and set them.
    void pushInputs();
    // Loop: read every observed variable; a NaN or infinite Real is an error naming the variable.
    void pullObserved(double time);

private:
    template <typename T>
    static const T* slot(ValueBlock<T>& block, unsigned ref);
    template <typename T>
    static void connect(InputBlock<T>& inputs, unsigned ref, const T* source);

    LoadedComponent loaded_;
    ValueBlock<double> reals_;
    ValueBlock<int> integers_, booleans_;
    InputBlock<double> realInputs_;
    InputBlock<int> integerInputs_, booleanInputs_;
};

}  // namespace avcosim::master
