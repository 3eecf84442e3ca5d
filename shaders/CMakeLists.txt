tessera_add_shaders(tessera_shaders
  fullscreen.vert
  fill.comp
)
add_library(tessera::shaders ALIAS tessera_shaders)
