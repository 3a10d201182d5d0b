set(rls_conformance_start secondaryPathFile=${PROJECT_SOURCE_DIR}/fmu_controllers/fxlms/conformance_secondary_path.json)
add_fmu(RlsFeedforwardController
  SOURCES rls_feedforward_controller.cpp
  MODEL_DESCRIPTION ${PROJECT_SOURCE_DIR}/modelDescription/RlsFeedforwardController.xml
  LIBRARIES avcosim_adaptive_unit_common
  CONFORMANCE_START ${rls_conformance_start})
# The suite once more with the square-root form (the default is the fast one), FMU state included.
add_test(NAME RlsFeedforwardController.conformance_square_root
         COMMAND conformance ${AVCOSIM_FMU_DIR}/RlsFeedforwardController.fmu ${rls_conformance_start}
                 algorithm=square_root)
