# Numerics with no FMI in them, one library per area.
foreach(area lti signal robust adaptive)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
