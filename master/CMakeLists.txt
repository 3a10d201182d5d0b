# The master: importer (FMU loading), system description (SSD), stepping, recording, studies, CLI.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/importer/CMakeLists.txt)
  add_subdirectory(importer)
endif()

# System description, time grid, orderings and CSV: no FMU involved, testable on their own.
add_library(avcosim_master_base STATIC
  system/system_description.cpp
  system/ssd_reader.cpp
  system/ssd_writer.cpp
  stepping/time_grid.cpp
  stepping/algorithm.cpp
  stepping/step_order.cpp
  recorder/csv_recorder.cpp
  recorder/csv_table.cpp)
target_include_directories(avcosim_master_base PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(avcosim_master_base PUBLIC tinyxml2::tinyxml2)
