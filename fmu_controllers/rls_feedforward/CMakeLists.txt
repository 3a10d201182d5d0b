add_fmu(RlsFeedforwardController
  SOURCES rls_feedforward_controller.cpp
  MODEL_DESCRIPTION ${PROJECT_SOURCE_DIR}/modelDescription/RlsFeedforwardController.xml
  LIBRARIES avcosim_adaptive_unit_common
  RESOURCES ${AVCOSIM_SECONDARY_PATH_800} ${AVCOSIM_SECONDARY_PATH_1600} ${AVCOSIM_COUPLING_PATH_1600}
  RESOURCE_DEPENDS adaptive_path_estimates)
# The suite once more in each FMI version with the square-root form (the default is the fast one),
# FMU state included.
add_test(NAME RlsFeedforwardController.conformance_square_root
         COMMAND conformance ${AVCOSIM_FMU_DIR}/RlsFeedforwardController.fmu algorithm=square_root)
add_test(NAME RlsFeedforwardController.fmi3.conformance_square_root
         COMMAND conformance ${AVCOSIM_FMU_DIR}/fmi3/RlsFeedforwardController.fmu algorithm=square_root)
# The fast form started from observed samples (enableTime after the first steps): its FMU state
# then carries the history term of that start.
add_test(NAME RlsFeedforwardController.conformance_observed_start
         COMMAND conformance ${AVCOSIM_FMU_DIR}/RlsFeedforwardController.fmu enableTime=0.002)
