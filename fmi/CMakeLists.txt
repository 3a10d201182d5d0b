# The FMI 2.0 C ABI header, and the export layer every unit links.
add_library(avcosim_fmi_abi INTERFACE)
target_include_directories(avcosim_fmi_abi INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
