# One folder per test area; each adds its executables to CTest.
add_child_subdirectories()
