// Counts the heap allocations a test program makes while counting is on: every call of its
// operator new, and every malloc called from its statically linked code (the project's libraries;
// Eigen allocates with malloc) through the linker's --wrap=malloc, which linking this library
// adds. A malloc called from inside a shared library (an FMU's own code) is not seen.
#pragma once

namespace avcosim::testing {

void startCountingAllocations();  // the count starts from zero
long stopCountingAllocations();   // the allocations since the start

}  // namespace avcosim::testing
