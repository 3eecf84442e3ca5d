# The runtime library, one CMake library per layer. Each layer links only the ones below it:
#   core -> format -> ibr -> vulkan -> renderer -> ui -> shell -> app (tessera-view)
# shell (window, GPU context, presenter, fly camera, the shared flags) is also what the
# editor runs on. eval (metrics, results, plots; on core only) is used by app.
# export (glTF of a view; on format and ibr) is used by the baker and the editor.
# No layer here links OpenCV; format and ibr have no Vulkan (the baker links them too).
add_subdirectory(core)
add_subdirectory(eval)
add_subdirectory(format)
add_subdirectory(ibr)
add_subdirectory(export)
add_subdirectory(vulkan)
add_subdirectory(renderer)
add_subdirectory(ui)
add_subdirectory(shell)
add_subdirectory(app)
