# The DisturbanceSource unit; its class is a static library so tests can drive it directly.
add_library(avcosim_disturbance_source STATIC disturbance_source.cpp)
target_link_libraries(avcosim_disturbance_source PUBLIC avcosim_signal avcosim_fmi_layer)

add_fmu(DisturbanceSource
  SOURCES unit_entry.cpp
  MODEL_DESCRIPTION ${PROJECT_SOURCE_DIR}/modelDescription/DisturbanceSource.xml
  LIBRARIES avcosim_disturbance_source)
