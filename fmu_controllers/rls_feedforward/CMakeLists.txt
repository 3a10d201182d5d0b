add_fmu(RlsFeedforwardController
  SOURCES rls_feedforward_controller.cpp
  MODEL_DESCRIPTION ${PROJECT_SOURCE_DIR}/modelDescription/RlsFeedforwardController.xml
  LIBRARIES avcosim_adaptive_unit_common
  CONFORMANCE_START secondaryPathFile=${PROJECT_SOURCE_DIR}/fmu_controllers/fxlms/conformance_secondary_path.json)
