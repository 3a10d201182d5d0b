# The DisturbanceSource unit; its class is a static library so tests can drive it directly.
add_library(avcosim_disturbance_source STATIC disturbance_source.cpp)
target_include_directories(avcosim_disturbance_source PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(avcosim_disturbance_source PUBLIC avcosim_signal avcosim_fmi_layer)
# Variable specs use designated initializers; GCC 12 warns about each member left to its default.
target_compile_options(avcosim_disturbance_source PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-missing-field-initializers>)

add_fmu(DisturbanceSource
  SOURCES unit_entry.cpp
  MODEL_DESCRIPTION ${PROJECT_SOURCE_DIR}/modelDescription/DisturbanceSource.xml
  LIBRARIES avcosim_disturbance_source)
