# Heap-allocation counting for the tests that hold hot paths allocation-free (tests/plant,
# tests/master): malloc of the statically linked code is wrapped to count.
add_library(avcosim_allocation_counter STATIC allocation_counter.cpp)
target_link_options(avcosim_allocation_counter INTERFACE -Wl,--wrap=malloc)
