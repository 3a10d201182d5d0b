// Runs independent pieces of work (one per index) on the machine's cores: the mu sweeps call
// AB13MD once per frequency, and those calls dominate the DK iteration and the order sweep.
// Each index writes only its own result and every reduction over the indices is done afterwards
// in index order, so results do not depend on the number of threads or on their interleaving.
// What the sweeps call is reentrant: AB13MD and the 128 SLICOT, LAPACK and BLAS routines it calls
// keep no SAVEd or static data (their objects have no .bss or .data symbols), and DSDP, which has
// global tables, is called from one thread only (robust_margins.cpp).
#pragma once

#include <cstddef>
#include <functional>

namespace avcosim::robust {

// The variable that sets the number of threads parallelFor uses (a positive integer).
inline constexpr const char* kThreadsVariable = "AVCOSIM_THREADS";

// The number of threads parallelFor uses: the last setParallelThreads value, else AVCOSIM_THREADS
// when set, else std::thread::hardware_concurrency() (at least 1). The variable is read once, at
// the first call; throws std::invalid_argument naming it when it is not a positive integer.
std::size_t parallelThreads();

// Sets the number of threads for the rest of the process (a design tool option, tests comparing 1
// and N threads); 0 returns to the default above. Not to be called while a parallelFor runs.
void setParallelThreads(std::size_t threads);

// Calls work(i) once for each i in [0, count), on up to parallelThreads() threads; work must only
// touch what belongs to its own index. Rethrows the exception of the lowest index that threw,
// after every thread has finished (on one thread the first failure ends the loop).
void parallelFor(std::size_t count, const std::function<void(std::size_t)>& work);

}  // namespace avcosim::robust
