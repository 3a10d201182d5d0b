# The ThreeCartPlant unit. Its classes form a static library so that tests can drive the unit
# and its steppers directly as well as through the packed FMU.
add_library(avcosim_three_cart_plant STATIC
  zoh_stepper.cpp
  cvode_stepper.cpp
  input_delay.cpp
  structure_overrides.cpp
  three_cart_plant.cpp)
target_link_libraries(avcosim_three_cart_plant
  PUBLIC avcosim_plant_model avcosim_signal avcosim_fmi_layer ${AVCOSIM_CVODE_LIBS})

add_fmu(ThreeCartPlant
  SOURCES unit_entry.cpp
  MODEL_DESCRIPTION ${PROJECT_SOURCE_DIR}/modelDescription/ThreeCartPlant.xml
  LIBRARIES avcosim_three_cart_plant
  RESOURCES ${AVCOSIM_PLANT_RESOURCES})
