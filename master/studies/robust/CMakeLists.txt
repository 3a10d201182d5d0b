# The robust study (`avcosim study robust`): designs, mu analyses, worst case and co-simulation.
add_library(avcosim_study_robust STATIC
  controller_robustness.cpp
  plant_realisation.cpp
  robust_loop_system.cpp
  robust_cosimulation.cpp
  robust_metrics.cpp
  robust_report.cpp
  bode_comparison.cpp
  robust_study.cpp)
target_link_libraries(avcosim_study_robust PUBLIC avcosim_study_common avcosim_robust_problem)
