# The FMI 2.0 and FMI 3.0 C ABI headers (fmi/fmi2_abi.h, fmi/fmi3_abi.h), and the export layer
# every unit links.
add_library(avcosim_fmi_abi INTERFACE)

# Everything behind the entry points: state machine, value access, FMU state, logging, rules,
# the resource resolver. Static: units pull in what they use (StateWriter/StateReader, the rules).
add_library(avcosim_fmi_layer STATIC
  src/call_state.cpp
  src/component.cpp
  src/component_state.cpp
  src/log_message.cpp
  src/resource_file.cpp
  src/resource_uri.cpp
  src/state_stream.cpp
  src/variable_rules.cpp)
target_link_libraries(avcosim_fmi_layer PUBLIC avcosim_fmi_abi)

# The entry points of each version as objects, so that linking one of these targets always puts
# every one of its functions into the unit's MODULE (a static archive would drop unreferenced
# ones). A unit's FMI 2.0 and FMI 3.0 libraries are two MODULEs built from the same unit objects.
add_library(avcosim_fmi_export OBJECT src/fmi2_functions.cpp)
target_link_libraries(avcosim_fmi_export PUBLIC avcosim_fmi_layer)
set(AVCOSIM_FMI_EXPORT_MAP ${CMAKE_CURRENT_SOURCE_DIR}/fmi2_exports.map CACHE INTERNAL "version script of FMI 2.0 unit libraries")

add_library(avcosim_fmi3_export OBJECT src/fmi3_functions.cpp)
target_link_libraries(avcosim_fmi3_export PUBLIC avcosim_fmi_layer)
set(AVCOSIM_FMI3_EXPORT_MAP ${CMAKE_CURRENT_SOURCE_DIR}/fmi3_exports.map CACHE INTERNAL "version script of FMI 3.0 unit libraries")

# modelDescription.xml generation and comparison, for the <id>_describe tools.
add_library(avcosim_fmi_describe STATIC src/model_description_writer.cpp src/model_description_compare.cpp)
target_link_libraries(avcosim_fmi_describe PUBLIC avcosim_fmi_layer PRIVATE tinyxml2::tinyxml2)
add_library(avcosim_fmi_describe_main OBJECT src/describe_main.cpp)
target_link_libraries(avcosim_fmi_describe_main PUBLIC avcosim_fmi_describe)
