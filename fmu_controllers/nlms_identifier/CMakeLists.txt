add_fmu(NlmsIdentifier
  SOURCES nlms_identifier.cpp
  MODEL_DESCRIPTION ${PROJECT_SOURCE_DIR}/modelDescription/NlmsIdentifier.xml
  LIBRARIES avcosim_adaptive_unit_common)
