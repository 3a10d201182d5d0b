# Study "comparison" (thesis ch. 6): best robust vs best adaptive controller on the wide-band plant.
add_library(avcosim_study_comparison STATIC
  disturbance_cases.cpp
  compared_controllers.cpp
  contenders.cpp
  comparison_run.cpp
  control_scores.cpp
  controller_step_timing.cpp
  comparison_study.cpp)
target_link_libraries(avcosim_study_comparison PUBLIC avcosim_study_common avcosim_comparison_design)
