# Numerics with no FMI in them, one library per area (lti, signal, robust, adaptive, and the
# design problems built on them); targets link by name, so the order of the folders does not matter.
add_child_subdirectories()
