# The FMI export layer: its pieces in process (both versions' entry points linked into one test
# executable), and ConformanceProbe packed as real FMI 2.0 and FMI 3.0 FMUs.
add_fmu(ConformanceProbe
  SOURCES conformance_probe.cpp
  MODEL_DESCRIPTION ${CMAKE_CURRENT_SOURCE_DIR}/ConformanceProbe.xml
  RESOURCES ${CMAKE_CURRENT_SOURCE_DIR}/greeting.txt)

add_executable(fmi_tests
  resource_uri_test.cpp
  resource_file_test.cpp
  call_state_test.cpp
  variable_rules_test.cpp
  state_stream_test.cpp
  model_description_test.cpp
  layer_test.cpp
  fmi3_layer_test.cpp
  $<TARGET_OBJECTS:ConformanceProbe_unit>)
target_link_libraries(fmi_tests PRIVATE avcosim_fmi_export avcosim_fmi3_export avcosim_fmi_describe tinyxml2::tinyxml2
                      GTest::gtest_main)
target_compile_definitions(fmi_tests PRIVATE AVCOSIM_PROBE_RESOURCES="${CMAKE_CURRENT_SOURCE_DIR}")
include(GoogleTest)
gtest_discover_tests(fmi_tests)

# The generated descriptions of the probe against the official schema of each version.
find_program(AVCOSIM_XMLLINT xmllint)
if(AVCOSIM_XMLLINT)
  foreach(version 2 3)
    set(schema ${PROJECT_SOURCE_DIR}/modelDescription/schema/fmi${version}/fmi${version}ModelDescription.xsd)
    set(generated ${CMAKE_CURRENT_BINARY_DIR}/ConformanceProbe.fmi${version}.generated.xml)
    set(flags "")
    if(version STREQUAL "3")
      set(flags --fmi3)
    endif()
    add_custom_command(OUTPUT ${generated} COMMAND ConformanceProbe_describe ${flags} --write ${generated}
                       DEPENDS ConformanceProbe_describe VERBATIM)
    add_custom_target(ConformanceProbe_fmi${version}_generated_description ALL DEPENDS ${generated})
    add_test(NAME ConformanceProbe.fmi${version}.generated_schema
             COMMAND ${AVCOSIM_XMLLINT} --noout --schema ${schema} ${generated})
  endforeach()
endif()
