add_library(avcosim_lti STATIC
  state_space.cpp state_space_json.cpp loop_closure.cpp interconnect.cpp sum_block.cpp
  transfer_function.cpp frequency_response.cpp stability.cpp riccati.cpp lqg.cpp held_input_stepper.cpp
  held_pulse_response.cpp)
# LAPACK for the ordered Schur form of the Riccati solver (SLICOT stays in core/robust).
target_link_libraries(avcosim_lti PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE LAPACK::LAPACK)
