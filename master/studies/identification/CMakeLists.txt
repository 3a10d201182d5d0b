# Study "identification" (issue 4): NLMS estimates of the four paths of the adaptive-study plant.
add_library(avcosim_study_identification STATIC identification_study.cpp)
target_link_libraries(avcosim_study_identification PUBLIC avcosim_study_common)
