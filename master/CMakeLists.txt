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
target_link_libraries(avcosim_master_base PUBLIC tinyxml2::tinyxml2)

# Systems of loaded FMUs and their step loop.
add_library(avcosim_master STATIC
  stepping/loaded_component.cpp
  stepping/coupled_component.cpp
  stepping/co_simulation.cpp
  stepping/run_requests.cpp)
target_link_libraries(avcosim_master PUBLIC avcosim_master_base avcosim_importer)

add_subdirectory(studies)
add_subdirectory(campaign)

add_executable(avcosim cli/main.cpp cli/unit_fault_report.cpp)
target_link_libraries(avcosim PRIVATE avcosim_studies avcosim_campaign CLI11::CLI11)
# The studies run the units packed in the build tree: building avcosim builds them.
add_dependencies(avcosim fmus)
