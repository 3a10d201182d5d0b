# The robust study's design problem (thesis ch. 4, Annex A) as code: weights, the design model of
# the carts, the generalized plant, its uncertain LFT, the H-infinity design and mu analyses, the
# study's designs and their record on file.
add_library(avcosim_robust_problem STATIC
  first_order_weight.cpp
  study_weights.cpp
  cart_model.cpp
  generalized_plant.cpp
  real_parameter.cpp
  uncertain_plant.cpp
  hinf_design.cpp
  analysis_grid.cpp
  disturbance_loop.cpp
  sampled_stability.cpp
  order_reduction.cpp
  robust_designs.cpp
  design_record.cpp)
target_link_libraries(avcosim_robust_problem PUBLIC avcosim_lti avcosim_robust avcosim_plant_model)
