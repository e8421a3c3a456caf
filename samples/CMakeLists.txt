add_subdirectory(pathrail)
