# LtiController: a state-space controller from a JSON resource (core/lti), exact ZOH stepping.
add_fmu(LtiController
  SOURCES lti_controller.cpp
  MODEL_DESCRIPTION ${PROJECT_SOURCE_DIR}/modelDescription/LtiController.xml
  LIBRARIES avcosim_lti
  RESOURCES ${CMAKE_CURRENT_SOURCE_DIR}/resources/example_gain.json)
