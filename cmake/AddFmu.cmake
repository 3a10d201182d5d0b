# add_fmu(<ModelIdentifier>
#         SOURCES <files...>                 the unit's C++ (defines avcosimUnitInfo/avcosimMakeUnit)
#         MODEL_DESCRIPTION <file>           <dir>/<ModelIdentifier>.xml, the FMI 2.0 description
#                                            (checked in); the FMI 3.0 one is <dir>/fmi3/<ModelIdentifier>.xml
#         [LIBRARIES <targets...>]
#         [RESOURCES <files...>]             copied flat into resources/
#         [RESOURCE_DEPENDS <targets...>]    targets that generate resources
#         [CONFORMANCE_START <NAME=VALUE...>]) start values the conformance runs need
#
# Both FMI versions are built from the same unit objects and the same registration.
# Targets made for each unit:
#   <id>_unit       OBJECT library of SOURCES, linked with LIBRARIES. Put extra include
#                   directories or definitions for the unit's sources on this target.
#   <id>            the unit's FMI 2.0 MODULE (fmu_binaries/<id>.so): the objects + the FMI 2.0
#                   export layer. A linker version script keeps every symbol local except fmi2*.
#   <id>_fmi3       the unit's FMI 3.0 MODULE (fmu_binaries/fmi3/<id>.so), exporting fmi3* only.
#   <id>_describe   executable printing (no argument), writing (--write FILE) or checking
#                   (--check FILE) the description generated from the unit's registration;
#                   --fmi3 first for the FMI 3.0 one.
#   <id>_fmu        packs ${AVCOSIM_FMU_DIR}/<id>.fmu (FMI 2.0): modelDescription.xml (the
#                   checked-in file; the generated one, with a warning, while none is checked in),
#                   binaries/linux64/<id>.so, resources/.
#   <id>_fmi3_fmu   packs ${AVCOSIM_FMU_DIR}/fmi3/<id>.fmu (FMI 3.0): the same with the FMI 3.0
#                   description and binaries/<processor>-linux/<id>.so (x86_64-linux here).
# Build target update_model_descriptions regenerates every checked-in modelDescription file.
#
# Tests registered for each unit:
#   <id>.model_description, <id>.fmi3.model_description
#                           the checked-in file against the generated one, semantically
#                           (variables, value references, causality, variability, initial, start
#                           values, units, descriptions, GUID / instantiation token, capability
#                           flags, model structure); prints every difference.
#   <id>.conformance, <id>.fmi3.conformance
#                           tests/conformance: the packed FMU through its C ABI (calling sequence,
#                           every call in every state, bad arguments, non-finite values and steps,
#                           reset, FMU state, two instances, leaks over 3000 cycles), with
#                           CONFORMANCE_START applied before initialization.
#   <id>.fmi_versions_agree the FMI 2.0 and FMI 3.0 FMUs expose the same variables and give
#                           bit-identical outputs on the same inputs (tests/conformance).
# (tests/schema validates every checked-in description against the official schema of its version.)
#
# avcosim_pack_fmu(<id> LIBRARY <target> MODEL_DESCRIPTION <file> DIRECTORY <dir>
#                  [FMI_VERSION 2|3] [RESOURCES <files...>] [DEPENDS <targets...>])
#   target <id>_fmu (FMI 2.0, the default) or <id>_fmi3_fmu packing <dir>/<id>.fmu from any shared
#   library target (also one that does not use the export layer, as the foreign test FMUs do):
#   modelDescription.xml, binaries/<platform>/<id>.so, resources/ (zip, as FMI 2.0 §2.3 and
#   FMI 3.0 §2.5 lay it out).
set(AVCOSIM_FMU_DIR ${CMAKE_BINARY_DIR}/fmus CACHE INTERNAL "where packed FMUs go")
add_custom_target(fmus ALL)
add_custom_target(update_model_descriptions)

set(AVCOSIM_FMI3_PLATFORM ${CMAKE_SYSTEM_PROCESSOR}-linux CACHE INTERNAL "FMI 3.0 platform tuple of the unit binaries")

# The MODULE of one FMI version: the unit's objects, that version's entry points, nothing else
# exported (symbols of static libraries stay inside the FMU).
function(avcosim_unit_module target id export_objects export_map output_directory libraries)
  add_library(${target} MODULE $<TARGET_OBJECTS:${id}_unit>)
  target_link_libraries(${target} PRIVATE ${export_objects} ${libraries})
  set_target_properties(${target} PROPERTIES PREFIX "" OUTPUT_NAME ${id}
                        LIBRARY_OUTPUT_DIRECTORY ${output_directory} LINK_DEPENDS ${export_map})
  # Symbols of static libraries stay inside the FMU; only the fmi* entry points are exported. A
  # sanitized unit takes the sanitizer runtime from the (sanitized) program that loads it, so it
  # keeps those symbols undefined.
  target_link_options(${target} PRIVATE -Wl,--exclude-libs,ALL $<$<NOT:$<BOOL:${AVCOSIM_SANITIZE}>>:-Wl,--no-undefined>
                      -Wl,--version-script=${export_map})
endfunction()

# The description a unit packs: the checked-in file, or while there is none the generated one.
function(avcosim_packed_description out_var id checked_in fmi_version)
  set(description ${checked_in})
  if(NOT EXISTS ${checked_in})
    message(WARNING "add_fmu(${id}): ${checked_in} does not exist; packing the generated description "
                    "until it is checked in (build the target update_model_descriptions)")
    set(flags "")
    set(folder ${CMAKE_BINARY_DIR}/fmu_generated)
    if(fmi_version STREQUAL "3")
      set(flags --fmi3)
      set(folder ${folder}/fmi3)
    endif()
    set(description ${folder}/${id}.xml)
    add_custom_command(OUTPUT ${description}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${folder}
      COMMAND ${id}_describe ${flags} --write ${description}
      DEPENDS ${id}_describe VERBATIM)
  endif()
  set(${out_var} ${description} PARENT_SCOPE)
endfunction()

function(add_fmu id)
  cmake_parse_arguments(F "" "MODEL_DESCRIPTION"
                        "SOURCES;LIBRARIES;RESOURCES;RESOURCE_DEPENDS;CONFORMANCE_START" ${ARGN})
  if(NOT F_MODEL_DESCRIPTION)
    message(FATAL_ERROR "add_fmu(${id}): MODEL_DESCRIPTION is required")
  endif()
  if(NOT F_SOURCES)
    message(FATAL_ERROR "add_fmu(${id}): SOURCES is required")
  endif()
  get_filename_component(description_dir ${F_MODEL_DESCRIPTION} DIRECTORY)
  set(fmi3_description ${description_dir}/fmi3/${id}.xml)

  add_library(${id}_unit OBJECT ${F_SOURCES})
  target_link_libraries(${id}_unit PUBLIC avcosim_fmi_layer ${F_LIBRARIES})

  avcosim_unit_module(${id} ${id} avcosim_fmi_export ${AVCOSIM_FMI_EXPORT_MAP}
                      ${CMAKE_BINARY_DIR}/fmu_binaries "${F_LIBRARIES}")
  avcosim_unit_module(${id}_fmi3 ${id} avcosim_fmi3_export ${AVCOSIM_FMI3_EXPORT_MAP}
                      ${CMAKE_BINARY_DIR}/fmu_binaries/fmi3 "${F_LIBRARIES}")

  add_executable(${id}_describe $<TARGET_OBJECTS:${id}_unit>)
  target_link_libraries(${id}_describe PRIVATE avcosim_fmi_describe_main ${F_LIBRARIES})
  add_custom_target(${id}_update_model_description
    COMMAND ${id}_describe --write ${F_MODEL_DESCRIPTION}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${description_dir}/fmi3
    COMMAND ${id}_describe --fmi3 --write ${fmi3_description}
    COMMENT "Writing ${F_MODEL_DESCRIPTION} and ${fmi3_description}" VERBATIM)
  add_dependencies(update_model_descriptions ${id}_update_model_description)

  avcosim_packed_description(description ${id} ${F_MODEL_DESCRIPTION} 2)
  avcosim_packed_description(description3 ${id} ${fmi3_description} 3)
  avcosim_pack_fmu(${id} LIBRARY ${id} MODEL_DESCRIPTION ${description} DIRECTORY ${AVCOSIM_FMU_DIR}
                   RESOURCES ${F_RESOURCES} DEPENDS ${F_RESOURCE_DEPENDS})
  avcosim_pack_fmu(${id} FMI_VERSION 3 LIBRARY ${id}_fmi3 MODEL_DESCRIPTION ${description3}
                   DIRECTORY ${AVCOSIM_FMU_DIR}/fmi3 RESOURCES ${F_RESOURCES} DEPENDS ${F_RESOURCE_DEPENDS})
  add_dependencies(fmus ${id}_fmu ${id}_fmi3_fmu)

  add_test(NAME ${id}.model_description COMMAND ${id}_describe --check ${F_MODEL_DESCRIPTION})
  add_test(NAME ${id}.fmi3.model_description COMMAND ${id}_describe --fmi3 --check ${fmi3_description})
  # The conformance executables are defined in tests/conformance; add_test resolves them at generation.
  add_test(NAME ${id}.conformance COMMAND conformance ${AVCOSIM_FMU_DIR}/${id}.fmu ${F_CONFORMANCE_START})
  add_test(NAME ${id}.fmi3.conformance COMMAND conformance ${AVCOSIM_FMU_DIR}/fmi3/${id}.fmu ${F_CONFORMANCE_START})
  add_test(NAME ${id}.fmi_versions_agree
           COMMAND fmi_versions_agree ${AVCOSIM_FMU_DIR}/${id}.fmu ${AVCOSIM_FMU_DIR}/fmi3/${id}.fmu ${F_CONFORMANCE_START})
endfunction()

function(avcosim_pack_fmu id)
  cmake_parse_arguments(P "" "LIBRARY;MODEL_DESCRIPTION;DIRECTORY;FMI_VERSION" "RESOURCES;DEPENDS" ${ARGN})
  foreach(required LIBRARY MODEL_DESCRIPTION DIRECTORY)
    if(NOT P_${required})
      message(FATAL_ERROR "avcosim_pack_fmu(${id}): ${required} is required")
    endif()
  endforeach()
  if(NOT P_FMI_VERSION OR P_FMI_VERSION STREQUAL "2")
    set(platform linux64)
    set(target ${id}_fmu)
    set(stage ${CMAKE_BINARY_DIR}/fmu_stage/${id})
  elseif(P_FMI_VERSION STREQUAL "3")
    set(platform ${AVCOSIM_FMI3_PLATFORM})
    set(target ${id}_fmi3_fmu)
    set(stage ${CMAKE_BINARY_DIR}/fmu_stage/fmi3/${id})
  else()
    message(FATAL_ERROR "avcosim_pack_fmu(${id}): FMI_VERSION must be 2 or 3, not ${P_FMI_VERSION}")
  endif()
  set(fmu ${P_DIRECTORY}/${id}.fmu)
  set(copy_resources "")
  foreach(r ${P_RESOURCES})
    list(APPEND copy_resources COMMAND ${CMAKE_COMMAND} -E copy ${r} ${stage}/resources/)
  endforeach()
  add_custom_command(
    OUTPUT ${fmu}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${stage}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${stage}/binaries/${platform} ${stage}/resources ${P_DIRECTORY}
    COMMAND ${CMAKE_COMMAND} -E copy ${P_MODEL_DESCRIPTION} ${stage}/modelDescription.xml
    COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:${P_LIBRARY}> ${stage}/binaries/${platform}/${id}.so
    ${copy_resources}
    COMMAND ${CMAKE_COMMAND} -E rm -f ${fmu}
    COMMAND ${CMAKE_COMMAND} -E chdir ${stage} ${CMAKE_COMMAND} -E tar cf ${fmu} --format=zip
            modelDescription.xml binaries resources
    DEPENDS ${P_LIBRARY} ${P_MODEL_DESCRIPTION} ${P_RESOURCES} ${P_DEPENDS}
    COMMENT "Packing ${fmu}"
    VERBATIM)
  add_custom_target(${target} DEPENDS ${fmu})
endfunction()
