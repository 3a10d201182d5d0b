# The plant-side units, ThreeCartPlant and DisturbanceSource (their model is core/plant).
set(AVCOSIM_PLANT_RESOURCES
    ${AVCOSIM_PLANT_RESOURCE_DIR}/robust_study.urdf
    ${AVCOSIM_PLANT_RESOURCE_DIR}/adaptive_study.urdf
    CACHE INTERNAL "the shipped structure files")
add_child_subdirectories()
