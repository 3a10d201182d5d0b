add_library(avcosim_lti STATIC state_space.cpp)
target_include_directories(avcosim_lti PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(avcosim_lti PUBLIC Eigen3::Eigen)
