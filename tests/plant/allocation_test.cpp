// doStep must not allocate. Counts operator new, and malloc calls from the statically linked
// project code (Eigen allocates with malloc) through the linker's --wrap=malloc.
#include "tests/allocation_counter/allocation_counter.hpp"
#include "tests/plant/unit_fixture.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

// Keeps the compiler from eliding an allocation whose result is unused.
static void keepAlive(const Eigen::MatrixXd& m) {
    volatile double sink = m(0, 0);
    (void)sink;
}

namespace avcosim::plant {
namespace {

long allocationsOver(test::PlantUnderTest& p, double t0) {
    avcosim::testing::startCountingAllocations();
    double t = t0;
    for (int k = 0; k < 200; ++k) {
        const double h = k < 100 ? 0.01 : 0.005;  // a change of step recomputes the exact map
        p.step(t, h, std::sin(t), std::cos(t));
        t += h;
    }
    return avcosim::testing::stopCountingAllocations();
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
    avcosim::testing::startCountingAllocations();
    auto* v = new std::vector<double>(100);
    EXPECT_EQ(avcosim::testing::stopCountingAllocations(), 2);
    delete v;
    avcosim::testing::startCountingAllocations();
    {
        const Eigen::MatrixXd m = Eigen::MatrixXd::Identity(30, 30);
        keepAlive(m);
    }
    EXPECT_EQ(avcosim::testing::stopCountingAllocations(), 1);
}

}  // namespace
}  // namespace avcosim::plant
