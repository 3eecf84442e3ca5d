tessera_add_shaders(tessera_shaders
  fullscreen.vert
  fullscreen_uv.frag
  fill.comp
)
add_library(tessera::shaders ALIAS tessera_shaders)
