// Runs independent pieces of work (one per index) on the machine's cores: the mu sweeps call
// AB13MD once per frequency, and those calls dominate the DK iteration and the order sweep.
#pragma once

#include <cstddef>
#include <functional>

namespace avcosim::robust {

// Calls work(i) once for each i in [0, count), on up to std::thread::hardware_concurrency()
// threads; work must only touch what belongs to its own index. Rethrows the exception of the
// lowest index that threw, after every thread has finished (on one thread the first failure
// ends the loop).
void parallelFor(std::size_t count, const std::function<void(std::size_t)>& work);

}  // namespace avcosim::robust
