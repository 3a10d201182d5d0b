# Generic conformance suite: `conformance <unit.fmu> [NAME=VALUE...]` for an FMI 2.0 or FMI 3.0
# FMU, registered per unit and version by add_fmu as <id>.conformance and <id>.fmi3.conformance;
# `fmi_versions_agree <unit.fmu> <fmi3/unit.fmu> [NAME=VALUE...]` as <id>.fmi_versions_agree.
# Their own mains read the FMU paths, so they link GTest::gtest, not gtest_main. FMI 2.0 FMUs are
# loaded by the master's importer, FMI 3.0 ones by the suite's own loader (fmi3_tested_fmu).
add_library(avcosim_tested_fmu STATIC tested_fmu.cpp fmi2_tested_fmu.cpp fmi3_tested_fmu.cpp drive.cpp
            start_arguments.cpp)
target_link_libraries(avcosim_tested_fmu PUBLIC avcosim_importer PRIVATE tinyxml2::tinyxml2 avcosim_libzip
                      ${CMAKE_DL_LIBS})

add_executable(conformance conformance_main.cpp conformance_fixture.cpp conformance_test.cpp fmi2_calls_test.cpp
               fmi3_calls_test.cpp step_size_flag_test.cpp state_corruption_test.cpp)
target_link_libraries(conformance PRIVATE avcosim_tested_fmu GTest::gtest)

add_executable(fmi_versions_agree versions_agree_main.cpp)
target_link_libraries(fmi_versions_agree PRIVATE avcosim_tested_fmu GTest::gtest)

# The importer itself, on the packed ConformanceProbe.
add_executable(importer_tests importer_test.cpp)
target_link_libraries(importer_tests PRIVATE avcosim_importer avcosim_libzip GTest::gtest_main)
add_dependencies(importer_tests ConformanceProbe_fmu)
target_compile_definitions(importer_tests PRIVATE AVCOSIM_PROBE_FMU="${AVCOSIM_FMU_DIR}/ConformanceProbe.fmu")
include(GoogleTest)
gtest_discover_tests(importer_tests)
