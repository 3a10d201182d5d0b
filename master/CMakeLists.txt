# The master: importer (FMU loading), system description (SSD), stepping, recording, studies, CLI.
add_subdirectory(importer)

# System description, time grid, orderings and CSV: no FMU involved, testable on their own.
add_library(avcosim_master_base STATIC
  system/system_description.cpp
  system/ssd_reader.cpp
  system/ssd_writer.cpp
  stepping/time_grid.cpp
  stepping/algorithm.cpp
  stepping/step_order.cpp
  stepping/experiment.cpp
  recorder/crash_safe_file.cpp
  recorder/csv_recorder.cpp
  recorder/csv_file_observer.cpp
  recorder/time_series_recorder.cpp
  recorder/csv_table.cpp)
target_include_directories(avcosim_master_base PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(avcosim_master_base PUBLIC tinyxml2::tinyxml2)

# Systems of loaded FMUs and their step loop.
add_library(avcosim_master STATIC
  stepping/loaded_component.cpp
  stepping/coupled_component.cpp
  stepping/co_simulation.cpp
  stepping/run_requests.cpp)
target_link_libraries(avcosim_master PUBLIC avcosim_master_base avcosim_importer)

# Every study in its own folder, each defining its library; what they share is in studies/common.
add_subdirectory(studies/common)
add_subdirectory(studies/closed_loop)
add_subdirectory(studies/identification)
add_subdirectory(studies/adaptive)
add_subdirectory(studies/robust)
add_subdirectory(studies/comparison)
add_library(avcosim_studies STATIC studies/study_registry.cpp)
target_link_libraries(avcosim_studies PUBLIC avcosim_study_closed_loop avcosim_study_identification
                      avcosim_study_adaptive avcosim_study_robust avcosim_study_comparison)

add_executable(avcosim cli/main.cpp cli/unit_fault_report.cpp)
target_link_libraries(avcosim PRIVATE avcosim_studies CLI11::CLI11)
# The studies run the units packed in the build tree: building avcosim builds them.
add_dependencies(avcosim fmus)
