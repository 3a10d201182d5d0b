# The Monte-Carlo campaign (`avcosim campaign`): the comparison study's controllers on sampled
# plants, split over MPI ranks. The only library that links MPI.
add_library(avcosim_campaign STATIC
  case_seed.cpp
  plant_sample.cpp
  campaign_settings.cpp
  case_result.cpp
  run_stability.cpp
  case_runner.cpp
  results_log.cpp
  controller_statistics.cpp
  campaign_outputs.cpp
  campaign_progress.cpp
  mpi_session.cpp
  campaign.cpp
  campaign_command.cpp)
target_link_libraries(avcosim_campaign PUBLIC avcosim_study_comparison CLI11::CLI11 nlohmann_json::nlohmann_json
                      PRIVATE MPI::MPI_C)
# The C API only: without these, mpi.h pulls in the deprecated C++ bindings and their library.
target_compile_definitions(avcosim_campaign PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
