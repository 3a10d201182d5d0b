# Study "adaptive" (issue 4): FxLMS, feedback FxLMS and RLS co-simulated with the plant unit and
# run on FIR models, with their scores.
add_library(avcosim_study_adaptive STATIC
  control_loops.cpp
  control_metrics.cpp
  rls_order_sweep.cpp
  adaptive_study.cpp)
target_link_libraries(avcosim_study_adaptive PUBLIC avcosim_study_common)
