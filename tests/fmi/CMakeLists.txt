# The FMI export layer: its pieces in process, and ConformanceProbe packed as a real FMU.
add_fmu(ConformanceProbe
  SOURCES conformance_probe.cpp
  MODEL_DESCRIPTION ${CMAKE_CURRENT_SOURCE_DIR}/ConformanceProbe.xml
  RESOURCES ${CMAKE_CURRENT_SOURCE_DIR}/greeting.txt)

add_executable(fmi_tests
  resource_uri_test.cpp
  call_state_test.cpp
  variable_rules_test.cpp
  state_stream_test.cpp
  model_description_test.cpp
  layer_test.cpp
  $<TARGET_OBJECTS:ConformanceProbe_unit>)
target_link_libraries(fmi_tests PRIVATE avcosim_fmi_export avcosim_fmi_describe tinyxml2::tinyxml2 GTest::gtest_main)
target_compile_options(fmi_tests PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-missing-field-initializers>)
target_compile_definitions(fmi_tests PRIVATE AVCOSIM_PROBE_RESOURCES="${CMAKE_CURRENT_SOURCE_DIR}")
include(GoogleTest)
gtest_discover_tests(fmi_tests)

# The generated description of the probe against the FMI 2.0 schema.
find_program(AVCOSIM_XMLLINT xmllint)
set(fmi2_schema ${PROJECT_SOURCE_DIR}/modelDescription/schema/fmi2/fmi2ModelDescription.xsd)
if(AVCOSIM_XMLLINT AND EXISTS ${fmi2_schema})
  set(generated ${CMAKE_CURRENT_BINARY_DIR}/ConformanceProbe.generated.xml)
  add_custom_command(OUTPUT ${generated} COMMAND ConformanceProbe_describe --write ${generated}
                     DEPENDS ConformanceProbe_describe VERBATIM)
  add_custom_target(ConformanceProbe_generated_description ALL DEPENDS ${generated})
  add_test(NAME ConformanceProbe.generated_schema
           COMMAND ${AVCOSIM_XMLLINT} --noout --schema ${fmi2_schema} ${generated})
endif()
