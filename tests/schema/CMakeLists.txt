# Every checked-in model description (the file each FMU packs) must validate against the
# official FMI 2.0 schema kept in modelDescription/schema/fmi2.
find_program(XMLLINT xmllint)
if(NOT XMLLINT)
  message(FATAL_ERROR "xmllint not found: install the Debian package 'libxml2-utils'")
endif()
file(GLOB model_descriptions CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/modelDescription/*.xml)
foreach(md ${model_descriptions})
  get_filename_component(id ${md} NAME_WE)
  add_test(NAME ${id}.schema
           COMMAND ${XMLLINT} --noout --schema
                   ${PROJECT_SOURCE_DIR}/modelDescription/schema/fmi2/fmi2ModelDescription.xsd ${md})
endforeach()
