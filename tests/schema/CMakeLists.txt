# Every checked-in model description (the file each FMU packs) must validate against the official
# schema of its version, kept in modelDescription/schema: modelDescription/*.xml against FMI 2.0,
# modelDescription/fmi3/*.xml against FMI 3.0.
find_program(XMLLINT xmllint)
if(NOT XMLLINT)
  message(FATAL_ERROR "xmllint not found: install the Debian package 'libxml2-utils'")
endif()
foreach(version 2 3)
  set(folder ${PROJECT_SOURCE_DIR}/modelDescription)
  set(suffix schema)
  if(version STREQUAL "3")
    set(folder ${folder}/fmi3)
    set(suffix fmi3.schema)
  endif()
  file(GLOB model_descriptions CONFIGURE_DEPENDS ${folder}/*.xml)
  foreach(md ${model_descriptions})
    get_filename_component(id ${md} NAME_WE)
    add_test(NAME ${id}.${suffix}
             COMMAND ${XMLLINT} --noout --schema
                     ${PROJECT_SOURCE_DIR}/modelDescription/schema/fmi${version}/fmi${version}ModelDescription.xsd ${md})
  endforeach()
endforeach()
