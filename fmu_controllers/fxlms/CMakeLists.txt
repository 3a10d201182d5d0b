add_fmu(FxlmsController
  SOURCES fxlms_controller.cpp
  MODEL_DESCRIPTION ${PROJECT_SOURCE_DIR}/modelDescription/FxlmsController.xml
  LIBRARIES avcosim_adaptive_unit_common
  CONFORMANCE_START secondaryPathFile=${CMAKE_CURRENT_SOURCE_DIR}/conformance_secondary_path.json)
