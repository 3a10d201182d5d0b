# The three-cart structure (URDF + extension) and its models; FMI-free, used by the plant unit
# and by the master's studies.
add_library(avcosim_plant_model STATIC
  structure.cpp
  structure_loader.cpp
  linear_models.cpp
  plant_dynamics.cpp)
target_link_libraries(avcosim_plant_model
  PUBLIC avcosim_lti
  PRIVATE avcosim_urdfdom tinyxml2::tinyxml2)
