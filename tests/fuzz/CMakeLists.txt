# Fuzz targets: one per parser of outside input (structure URDF with its extension, SSD,
# state-space JSON, FIR files, design record, model description, FMU archive) and one per unit
# kind for its FMU state (fmi2DeSerializeFMUstate, then a step). In a build with AVCOSIM_FUZZ
# (Clang with AVCOSIM_SANITIZE) each is a libFuzzer program, run by scripts/fuzz.sh; elsewhere the
# same code is linked with replay_main.cpp. In every build ctest replays each target's seed corpus
# (corpus/<target>, written by the target fuzz_seeds) and every input that once made it crash,
# hang, leak or run out of memory (regressions/<target>; pending/<target> while the fix is not in).
set(fuzz_source ${CMAKE_CURRENT_SOURCE_DIR})

add_library(avcosim_fuzz_support STATIC scratch_folder.cpp unit_kinds.cpp)
target_compile_definitions(avcosim_fuzz_support PRIVATE AVCOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           AVCOSIM_FMU_DIR="${AVCOSIM_FMU_DIR}")

# avcosim_add_fuzz_target(<name> SOURCES <files...> LIBRARIES <targets...> [DEPENDS <targets...>]
#                         [DEFINITIONS <definitions...>]): executable fuzz_<name>, test fuzz.<name>.
set(AVCOSIM_FUZZ_TARGETS "" CACHE INTERNAL "fuzz target names, for scripts/fuzz.sh")
function(avcosim_add_fuzz_target name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBRARIES;DEPENDS;DEFINITIONS" ${ARGN})
  add_executable(fuzz_${name} ${F_SOURCES})
  target_link_libraries(fuzz_${name} PRIVATE avcosim_fuzz_support ${F_LIBRARIES})
  target_compile_definitions(fuzz_${name} PRIVATE ${F_DEFINITIONS})
  if(F_DEPENDS)
    add_dependencies(fuzz_${name} ${F_DEPENDS})
  endif()
  set(replay "")
  if(AVCOSIM_FUZZ)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    set(replay -runs=0 -timeout=10 -rss_limit_mb=2048)
  else()
    target_sources(fuzz_${name} PRIVATE replay_main.cpp)
  endif()
  set(inputs ${fuzz_source}/corpus/${name})
  if(EXISTS ${fuzz_source}/regressions/${name})
    list(APPEND inputs ${fuzz_source}/regressions/${name})
  endif()
  add_test(NAME fuzz.${name} COMMAND fuzz_${name} ${replay} ${inputs})
  # pending/<target>: inputs that still crash or hang code whose fix is being made elsewhere (see
  # pending/README.md). Their test, in the sanitizer build where each of them fails, expects a
  # failure, so it fails once none is left: then they move to regressions/.
  if(AVCOSIM_SANITIZE AND EXISTS ${fuzz_source}/pending/${name})
    add_test(NAME fuzz.${name}.pending COMMAND fuzz_${name} ${replay} ${fuzz_source}/pending/${name})
    set_tests_properties(fuzz.${name}.pending PROPERTIES WILL_FAIL TRUE)
  endif()
  set(AVCOSIM_FUZZ_TARGETS ${AVCOSIM_FUZZ_TARGETS} ${name} CACHE INTERNAL "")
endfunction()

avcosim_add_fuzz_target(urdf_structure SOURCES urdf_structure_fuzz.cpp LIBRARIES avcosim_plant_model)
avcosim_add_fuzz_target(ssd SOURCES ssd_fuzz.cpp LIBRARIES avcosim_master_base)
avcosim_add_fuzz_target(state_space_json SOURCES state_space_json_fuzz.cpp LIBRARIES avcosim_lti)
avcosim_add_fuzz_target(fir_file SOURCES fir_file_fuzz.cpp LIBRARIES avcosim_adaptive)
avcosim_add_fuzz_target(design_record SOURCES design_record_fuzz.cpp small_design_record.cpp
                        LIBRARIES avcosim_robust_problem)
avcosim_add_fuzz_target(model_description SOURCES model_description_fuzz.cpp LIBRARIES avcosim_importer)
avcosim_add_fuzz_target(fmu_archive SOURCES fmu_archive_fuzz.cpp LIBRARIES avcosim_importer)

add_executable(fuzz_write_seeds write_seeds.cpp small_design_record.cpp)
target_link_libraries(fuzz_write_seeds PRIVATE avcosim_fuzz_support avcosim_importer avcosim_robust_problem
                      avcosim_libzip)
target_compile_definitions(fuzz_write_seeds PRIVATE AVCOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The unit kinds of unit_kinds.cpp.
foreach(unit ThreeCartPlant DisturbanceSource LtiController NlmsIdentifier FxlmsController FeedbackFxlmsController
        RlsFeedforwardController)
  avcosim_add_fuzz_target(state_${unit} SOURCES unit_state_fuzz.cpp LIBRARIES avcosim_importer
                          DEPENDS ${unit}_fmu DEFINITIONS AVCOSIM_FUZZ_UNIT="${unit}")
  add_dependencies(fuzz_write_seeds ${unit}_fmu)
endforeach()
# Rewrites corpus/ in the source tree (commit the result): after a change of a seed's source
# file or of a unit's state format.
add_custom_target(fuzz_seeds COMMAND fuzz_write_seeds ${fuzz_source}/corpus DEPENDS fuzz_write_seeds VERBATIM)
