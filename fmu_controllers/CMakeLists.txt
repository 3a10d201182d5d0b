# One folder per controller unit.
add_child_subdirectories()
