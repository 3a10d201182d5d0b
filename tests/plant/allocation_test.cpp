// doStep must not allocate. Counts operator new, and malloc calls from the statically linked
// project code (Eigen allocates with malloc) through the linker's --wrap=malloc.
#include "tests/plant/unit_fixture.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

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

// Keeps the compiler from eliding an allocation whose result is unused.
static void keepAlive(const Eigen::MatrixXd& m) {
    volatile double sink = m(0, 0);
    (void)sink;
}

namespace avcosim::plant {
namespace {

long allocationsOver(test::PlantUnderTest& p, double t0) {
    allocations = 0;
    counting = true;
    double t = t0;
    for (int k = 0; k < 200; ++k) {
        const double h = k < 100 ? 0.01 : 0.005;  // a change of step recomputes the exact map
        p.step(t, h, std::sin(t), std::cos(t));
        t += h;
    }
    counting = false;
    return allocations;
}

TEST(NoAllocationInDoStep, EitherIntegratorWithDelayAndNoise) {
    for (const auto* integrator : {"exact", "cvode"}) {
        test::PlantUnderTest p;
        p.string("integrator") = integrator;
        p.real("inputDelay") = 0.05;
        p.real("sensorNoiseStd") = 0.01;
        p.initialize();
        p.step(0.0, 0.01, 0.0, 0.0);  // first step outside the count: nothing is allocated lazily either
        EXPECT_EQ(allocationsOver(p, 0.01), 0) << integrator;
    }
}

TEST(NoAllocationInDoStep, TheCounterSeesNewAndEigensMalloc) {
    allocations = 0;
    counting = true;
    auto* v = new std::vector<double>(100);
    counting = false;
    delete v;
    EXPECT_EQ(allocations, 2);
    allocations = 0;
    counting = true;
    {
        const Eigen::MatrixXd m = Eigen::MatrixXd::Identity(30, 30);
        keepAlive(m);
    }
    counting = false;
    EXPECT_EQ(allocations, 1);
}

}  // namespace
}  // namespace avcosim::plant
