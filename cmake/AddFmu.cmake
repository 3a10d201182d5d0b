# add_fmu(<ModelIdentifier>
#         SOURCES <files...>                 the unit's C++ (defines avcosimUnitInfo/avcosimMakeUnit)
#         MODEL_DESCRIPTION <file>           modelDescription/<ModelIdentifier>.xml
#         [LIBRARIES <targets...>]
#         [RESOURCES <files...>]             copied flat into resources/
#         [RESOURCE_DEPENDS <targets...>])   targets that generate resources
# Builds <ModelIdentifier>.so with the FMI 2.0 export layer and packs
# ${AVCOSIM_FMU_DIR}/<ModelIdentifier>.fmu: modelDescription.xml, binaries/linux64/, resources/.
set(AVCOSIM_FMU_DIR ${CMAKE_BINARY_DIR}/fmus CACHE INTERNAL "where packed FMUs go")
add_custom_target(fmus ALL)

function(add_fmu id)
  cmake_parse_arguments(F "" "MODEL_DESCRIPTION" "SOURCES;LIBRARIES;RESOURCES;RESOURCE_DEPENDS" ${ARGN})
  if(NOT F_MODEL_DESCRIPTION)
    message(FATAL_ERROR "add_fmu(${id}): MODEL_DESCRIPTION is required")
  endif()
  add_library(${id} MODULE ${F_SOURCES})
  target_link_libraries(${id} PRIVATE avcosim_fmi_export ${F_LIBRARIES})
  set_target_properties(${id} PROPERTIES PREFIX "" OUTPUT_NAME ${id}
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fmu_binaries)
  # Symbols of static libraries stay inside the FMU.
  target_link_options(${id} PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined)

  set(stage ${CMAKE_BINARY_DIR}/fmu_stage/${id})
  set(fmu ${AVCOSIM_FMU_DIR}/${id}.fmu)
  set(copy_resources "")
  foreach(r ${F_RESOURCES})
    list(APPEND copy_resources COMMAND ${CMAKE_COMMAND} -E copy ${r} ${stage}/resources/)
  endforeach()
  add_custom_command(
    OUTPUT ${fmu}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${stage}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${stage}/binaries/linux64 ${stage}/resources ${AVCOSIM_FMU_DIR}
    COMMAND ${CMAKE_COMMAND} -E copy ${F_MODEL_DESCRIPTION} ${stage}/modelDescription.xml
    COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:${id}> ${stage}/binaries/linux64/${id}.so
    ${copy_resources}
    COMMAND ${CMAKE_COMMAND} -E rm -f ${fmu}
    COMMAND ${CMAKE_COMMAND} -E chdir ${stage} ${CMAKE_COMMAND} -E tar cf ${fmu} --format=zip
            modelDescription.xml binaries resources
    DEPENDS ${id} ${F_MODEL_DESCRIPTION} ${F_RESOURCES} ${F_RESOURCE_DEPENDS}
    COMMENT "Packing ${id}.fmu"
    VERBATIM)
  add_custom_target(${id}_fmu DEPENDS ${fmu})
  add_dependencies(fmus ${id}_fmu)
endfunction()
