# The runtime library, one CMake library per layer. Each layer links only the ones below it:
#   core -> format -> ibr -> frame -> vulkan -> renderer -> ui -> shell -> app (tessera-view)
# frame (what a frame draws: settings, decoded views, the CPU warp solve, the view choice,
# the uniforms; no Vulkan, threads optional) is shared by the renderer and the web player.
# shell (window, GPU context, presenter, fly camera, the shared flags) is also what the
# editor runs on. eval (metrics, results, plots; on core only) is used by app.
# export (glTF of a view; on format and ibr) is used by the baker and the editor.
# No layer here links OpenCV; format, ibr and frame have no Vulkan (the baker links format
# and ibr too, the WebAssembly player core format, ibr and frame).
add_subdirectory(core)
add_subdirectory(eval)
add_subdirectory(format)
add_subdirectory(ibr)
add_subdirectory(export)
add_subdirectory(frame)
add_subdirectory(vulkan)
add_subdirectory(renderer)
add_subdirectory(ui)
add_subdirectory(shell)
add_subdirectory(app)
