# One folder per benchmark area; benchmarks print figures and assert nothing.
add_child_subdirectories()
