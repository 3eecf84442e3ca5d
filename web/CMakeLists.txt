add_subdirectory(shaders)
