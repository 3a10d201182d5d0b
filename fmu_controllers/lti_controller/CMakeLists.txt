# LtiController: a state-space controller from a JSON resource (core/lti), exact ZOH stepping.
#
# add_lti_controller_fmu(<ModelIdentifier> GUID <guid> DESCRIPTION <text> CONTROLLER_FILE <name>
#                        RESOURCES <files...> [RESOURCE_DEPENDS <targets...>])
# packs one more FMU from the same sources, with its own identity, model description
# (modelDescription/<ModelIdentifier>.xml) and default controllerFile among its RESOURCES.
set(LTI_CONTROLLER_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/lti_controller.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/shared_controller_models.cpp CACHE INTERNAL "")

function(add_lti_controller_fmu id)
  cmake_parse_arguments(C "" "GUID;DESCRIPTION;CONTROLLER_FILE" "RESOURCES;RESOURCE_DEPENDS" ${ARGN})
  foreach(required GUID DESCRIPTION CONTROLLER_FILE RESOURCES)
    if(NOT C_${required})
      message(FATAL_ERROR "add_lti_controller_fmu(${id}): ${required} is required")
    endif()
  endforeach()
  add_fmu(${id}
    SOURCES ${LTI_CONTROLLER_SOURCES}
    MODEL_DESCRIPTION ${PROJECT_SOURCE_DIR}/modelDescription/${id}.xml
    LIBRARIES avcosim_lti
    RESOURCES ${C_RESOURCES}
    RESOURCE_DEPENDS ${C_RESOURCE_DEPENDS})
  target_compile_definitions(${id}_unit PRIVATE
    AVCOSIM_CONTROLLER_ID="${id}"
    AVCOSIM_CONTROLLER_GUID="${C_GUID}"
    AVCOSIM_CONTROLLER_DESCRIPTION="${C_DESCRIPTION}"
    AVCOSIM_CONTROLLER_FILE="${C_CONTROLLER_FILE}")
endfunction()

add_lti_controller_fmu(LtiController
  GUID "{8c3e2f6a-41d7-4b9e-a2c5-7d10e3b94f21}"
  DESCRIPTION "Linear state-space controller from a JSON resource, exact over each communication step"
  CONTROLLER_FILE example_gain.json
  RESOURCES ${CMAKE_CURRENT_SOURCE_DIR}/resources/example_gain.json)
