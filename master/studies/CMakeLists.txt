# Every study in its own folder, each defining its library; what they share is in common/.
add_child_subdirectories()
add_library(avcosim_studies STATIC study_registry.cpp)
target_link_libraries(avcosim_studies PUBLIC avcosim_study_closed_loop avcosim_study_identification
                      avcosim_study_adaptive avcosim_study_robust avcosim_study_comparison)
