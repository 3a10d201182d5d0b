# The plant side: structure model library, the ThreeCartPlant and DisturbanceSource units.
set(AVCOSIM_PLANT_RESOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/resources/robust_study.urdf
    ${CMAKE_CURRENT_SOURCE_DIR}/resources/adaptive_study.urdf
    CACHE INTERNAL "the shipped structure files")
foreach(dir model three_cart_plant disturbance_source)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
