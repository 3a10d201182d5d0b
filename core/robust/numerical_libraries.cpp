#include "core/robust/numerical_libraries.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <system_error>

namespace avcosim::robust {

namespace {

// The object the dynamic linker binds `symbol` to for this process (its global scope, as the
// calls of this library are bound).
std::string providerOf(const char* symbol) {
    void* address = dlsym(RTLD_DEFAULT, symbol);
    Dl_info info{};
    if (!address || dladdr(address, &info) == 0 || !info.dli_fname) return "not loaded";
    std::error_code error;
    const std::filesystem::path file = std::filesystem::canonical(info.dli_fname, error);
    return error ? std::string(info.dli_fname) : file.string();
}

}  // namespace

NumericalLibraries numericalLibraries() {
    return {.blas = providerOf("dgemm_"),
            .lapack = providerOf("dgesvd_"),
            .slicot = providerOf("ab13md_"),
            .dsdp = providerOf("DSDPSolve"),
            .libm = providerOf("exp"),
            .fmaAndAvx2 = __builtin_cpu_supports("fma") && __builtin_cpu_supports("avx2")};
}

}  // namespace avcosim::robust
