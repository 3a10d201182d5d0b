#include "tests/allocation_counter/allocation_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
void count() {
    if (counting) ++allocations;
}
}  // namespace

extern "C" void* __real_malloc(std::size_t size);
extern "C" void* __wrap_malloc(std::size_t size) {
    count();
    return __real_malloc(size);
}

void* operator new(std::size_t size) {
    count();
    if (void* p = __real_malloc(size ? size : 1)) return p;  // counted once, not again as malloc
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace avcosim::testing {

void startCountingAllocations() {
    allocations = 0;
    counting = true;
}

long stopCountingAllocations() {
    counting = false;
    return allocations;
}

}  // namespace avcosim::testing
