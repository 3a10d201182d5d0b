# The campaign: its parts on known inputs (no FMU), then `avcosim campaign` run as processes, in
# one and in two MPI ranks, killed and resumed, with a broken unit (build avcosim, which builds
# the FMUs, first).
if(TARGET avcosim_campaign)
  add_executable(campaign_parts_test campaign_parts_test.cpp)
  target_link_libraries(campaign_parts_test PRIVATE avcosim_campaign GTest::gtest_main)
  add_test(NAME campaign.parts COMMAND campaign_parts_test)

  add_executable(campaign_runs_test campaign_runs_test.cpp)
  target_link_libraries(campaign_runs_test PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
  target_compile_definitions(campaign_runs_test PRIVATE AVCOSIM_EXE="$<TARGET_FILE:avcosim>"
    MPIEXEC="${MPIEXEC_EXECUTABLE}" AVCOSIM_FMU_DIR="${AVCOSIM_FMU_DIR}")
  add_dependencies(campaign_runs_test avcosim)
  foreach(check OneProcessAndTwoWriteTheSameCampaign OneThreadAndTwoWriteTheSameCampaign
                ResumingAfterAKillGivesTheSameCampaign
                ResumingInOneProcessAfterBothRanksOfATwoProcessRunWereKilledGivesTheSameCampaign
                ResumingAfterATruncatedResultsFileGivesTheSameCampaign
                ACaseThatFailsIsRecordedWithItsErrorAndTheOthersRun)
    add_test(NAME campaign.${check} COMMAND campaign_runs_test --gtest_filter=CampaignRuns.${check})
    set_tests_properties(campaign.${check} PROPERTIES ENVIRONMENT "AVCOSIM_FMU_DIR=${AVCOSIM_FMU_DIR}")
  endforeach()
endif()

# The runs' stability verdict against the H-infinity loop's spectral radius (needs the FMUs).
if(TARGET avcosim_campaign)
  add_executable(campaign_hinf_linear_loop_test hinf_linear_loop_test.cpp)
  target_link_libraries(campaign_hinf_linear_loop_test PRIVATE avcosim_campaign GTest::gtest_main)
  add_test(NAME campaign.hinf_linear_loop COMMAND campaign_hinf_linear_loop_test)
  set_tests_properties(campaign.hinf_linear_loop PROPERTIES ENVIRONMENT "AVCOSIM_FMU_DIR=${AVCOSIM_FMU_DIR}")
endif()
