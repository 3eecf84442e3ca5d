tessera_add_shaders(tessera_shaders
  fullscreen.vert
  fullscreen_position.vert
  fullscreen_uv.frag
  fill.comp
  planar.vert
  planar.frag
  warp.vert
  warp.frag
  blend.frag
  fill_pull.comp
  fill_pull_output.comp
  fill_push.comp
  fill_output.comp
  fill_list_tiles.comp
  warp_solve.comp
)
add_library(tessera::shaders ALIAS tessera_shaders)
