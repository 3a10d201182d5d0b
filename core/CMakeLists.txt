# Numerics with no FMI in them, one library per area (plant, lti, signal, robust, adaptive, and the
# design problems built on them); targets link by name, so the order of the folders does not matter.
add_child_subdirectories()
# Nothing here may link fmi/, a unit or the master (tests/layering holds the includes).
include(CoreFloor)
avcosim_check_core_floor()
