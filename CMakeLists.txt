cmake_minimum_required(VERSION 3.25)
project(avcosim VERSION 0.1.0 LANGUAGES C CXX Fortran)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Units are shared libraries built from static parts: everything is position independent, and
# only the fmi2* entry points are visible so that two FMUs never clash in one process.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_C_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra)
# Unit variables are registered with designated initializers (VariableSpec); GCC 12 warns about
# every member left to its default there.
add_compile_options($<$<CXX_COMPILER_ID:GNU>:-Wno-missing-field-initializers>)
# One include root: every project header is included by its path from here
# ("core/lti/state_space.hpp", "fmi/unit.hpp", "master/stepping/co_simulation.hpp").
include_directories(${PROJECT_SOURCE_DIR})
# The plant structures the units pack and the studies load; overridable at configure time.
set(AVCOSIM_PLANT_RESOURCE_DIR ${PROJECT_SOURCE_DIR}/fmu_plant/resources CACHE PATH
    "folder of the shipped plant structure files (robust_study.urdf, adaptive_study.urdf)")

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(AvcosimDependencies)
include(Sanitizers)
include(AddFmu)
include(AddSubdirectories)

enable_testing()

# The floors, each on the ones before it (tests and benchmarks check for the targets they need);
# below this level every folder adds its subfolders with add_child_subdirectories().
foreach(dir fmi core fmu_plant fmu_controllers master tests bench)
  add_subdirectory(${dir})
endforeach()
