add_fmu(FxlmsController
  SOURCES fxlms_controller.cpp
  MODEL_DESCRIPTION ${PROJECT_SOURCE_DIR}/modelDescription/FxlmsController.xml
  LIBRARIES avcosim_adaptive_unit_common
  RESOURCES ${AVCOSIM_SECONDARY_PATH_800} ${AVCOSIM_SECONDARY_PATH_1600} ${AVCOSIM_COUPLING_PATH_1600}
  RESOURCE_DEPENDS adaptive_path_estimates)
# The transform-domain form through the conformance suite too: observing for 8 samples first, with
# a step small enough for the suite's open-loop inputs, which no control of the unit reduces.
add_test(NAME FxlmsController.conformance.transform_domain
  COMMAND conformance ${AVCOSIM_FMU_DIR}/FxlmsController.fmu transformDomain=true stepSize=0.05
          regularisation=0.001 enableTime=0.005 secondaryPathFile=secondary_path_1600.json
          couplingPathFile=coupling_path_1600.json)
