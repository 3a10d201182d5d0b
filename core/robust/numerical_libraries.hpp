// Which numerical libraries the robust designs were computed with, as this process loaded them:
// another BLAS, LAPACK, SLICOT or C math library can round differently, and a D-K iteration can
// amplify a last-bit difference into another design.
#pragma once

#include <string>

namespace avcosim::robust {

struct NumericalLibraries {
    // The file of the shared object (symbolic links resolved, so that the name carries its
    // version) that provides dgemm_ (BLAS), dgesvd_ (LAPACK), ab13md_ (SLICOT), DSDPSolve (DSDP)
    // and exp (the C math library); "not loaded" when no loaded object provides the symbol.
    std::string blas, lapack, slicot, dsdp, libm;
    // Whether the processor has FMA and AVX2: glibc's libm then runs other variants of exp, log,
    // pow, sin and cos, whose last bits can differ from the plain SSE2 ones.
    bool fmaAndAvx2 = false;
};

// The libraries of this process; never throws for a missing symbol (see above).
NumericalLibraries numericalLibraries();

}  // namespace avcosim::robust
