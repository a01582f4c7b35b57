# The vigil command.
add_subdirectory(vigil)
