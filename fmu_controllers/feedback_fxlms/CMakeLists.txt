add_fmu(FeedbackFxlmsController
  SOURCES feedback_fxlms_controller.cpp
  MODEL_DESCRIPTION ${PROJECT_SOURCE_DIR}/modelDescription/FeedbackFxlmsController.xml
  LIBRARIES avcosim_adaptive_unit_common
  RESOURCES ${AVCOSIM_SECONDARY_PATH_800} ${AVCOSIM_SECONDARY_PATH_1600}
  RESOURCE_DEPENDS adaptive_path_estimates)
# The transform-domain form through the conformance suite too (see fxlms/CMakeLists.txt).
add_test(NAME FeedbackFxlmsController.conformance.transform_domain
  COMMAND conformance ${AVCOSIM_FMU_DIR}/FeedbackFxlmsController.fmu transformDomain=true stepSize=0.05
          regularisation=0.001 enableTime=0.005)
