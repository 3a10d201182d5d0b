# Study "closed_loop" (issue 2): LQG on the robust-study plant, co-simulation vs monolithic.
add_library(avcosim_study_closed_loop STATIC
  closed_loop_setup.cpp
  closed_loop_comparison.cpp
  closed_loop_study.cpp)
target_link_libraries(avcosim_study_closed_loop PUBLIC avcosim_study_common)
