# The web player's shaders: the renderer's GLSL (shaders/, with TESSERA_WEB: textures where
# Vulkan has storage images and buffers) and the web fill and display passes (this folder),
# compiled by glslc and cross-compiled by spirv-cross to GLSL ES 3.00 (WebGL2), packed into
# one ES module, player/shaders.js. With the page's own modules (web/player) it lands in
# build/share/tessera/web/player, the folder `tessera-bake export-web` copies.
find_program(SPIRV_CROSS spirv-cross)
if(NOT SPIRV_CROSS)
  message(STATUS "spirv-cross not found: the web player is not built")
  return()
endif()

set(web_out ${PROJECT_BINARY_DIR}/share/tessera/web)
set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
get_filename_component(web_dir ${CMAKE_CURRENT_SOURCE_DIR} DIRECTORY)
get_filename_component(renderer_shaders ${web_dir}/../shaders ABSOLUTE)
# name|source|spirv-cross flags. The layer passes' vertex shaders write Vulkan's clip depth
# [0, w] (reversed: near / z), which WebGL2 takes as it is with EXT_clip_control's
# ZERO_TO_ONE. The _fixup variants, for browsers without it, map it to GL's [-w, w]
# (--fixup-clipspace): the depth buffer then holds near / z through 2 near / z - 1, which
# keeps far fewer of its bits, so that nearly coplanar fragments can test differently.
set(web_shaders
    "planar.vert|${renderer_shaders}/planar.vert|"
    "planar_fixup.vert|${renderer_shaders}/planar.vert|--fixup-clipspace"
    "planar.frag|${renderer_shaders}/planar.frag|"
    "warp.vert|${renderer_shaders}/warp.vert|"
    "warp_fixup.vert|${renderer_shaders}/warp.vert|--fixup-clipspace"
    "warp.frag|${renderer_shaders}/warp.frag|"
    "blend.frag|${renderer_shaders}/blend.frag|"
    "blend4.frag|${renderer_shaders}/blend4.frag|"
    "fullscreen.vert|${renderer_shaders}/fullscreen.vert|"
    "fullscreen_position.vert|${renderer_shaders}/fullscreen_position.vert|"
    "fill_pull_output.frag|${CMAKE_CURRENT_SOURCE_DIR}/fill_pull_output.frag|"
    "fill_pull.frag|${CMAKE_CURRENT_SOURCE_DIR}/fill_pull.frag|"
    "fill_push.frag|${CMAKE_CURRENT_SOURCE_DIR}/fill_push.frag|"
    "fill_output.frag|${CMAKE_CURRENT_SOURCE_DIR}/fill_output.frag|"
    "blit.frag|${CMAKE_CURRENT_SOURCE_DIR}/blit.frag|")

set(es_sources)
set(pack_args)
foreach(entry ${web_shaders})
  string(REPLACE "|" ";" fields "${entry}")
  list(GET fields 0 name)
  list(GET fields 1 src)
  list(LENGTH fields n)
  set(flags)
  if(n GREATER 2)
    list(GET fields 2 flags)
  endif()
  # GLSL ES 3.00 matches varyings by name, not location: both stages' are renamed by location.
  if(name MATCHES "\\.vert$")
    set(direction out)
  else()
    set(direction in)
  endif()
  foreach(location 0 1 2 3)
    list(APPEND flags --rename-interface-variable ${direction} ${location} tessera_varying${location})
  endforeach()
  set(spv ${gen_dir}/${name}.spv)
  set(es ${gen_dir}/${name}.glsl)
  set(dep ${gen_dir}/${name}.d)
  add_custom_command(
    OUTPUT ${es}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_dir}
    COMMAND ${GLSLC} --target-env=vulkan1.2 -DTESSERA_WEB -MD -MF ${dep} -MT ${es}
            -I ${renderer_shaders} -o ${spv} ${src}
    COMMAND ${SPIRV_CROSS} --es --version 300 --remove-unused-variables ${flags}
            --output ${es} ${spv}
    DEPENDS ${src}
    DEPFILE ${dep}
    COMMENT "glslc + spirv-cross ${name} (web)"
    VERBATIM)
  list(APPEND es_sources ${es})
endforeach()

set(shaders_js ${web_out}/player/shaders.js)
add_custom_command(
  OUTPUT ${shaders_js}
  COMMAND ${CMAKE_COMMAND} -DOUT=${shaders_js} "-DSOURCES=${es_sources}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/PackShaders.cmake
  DEPENDS ${es_sources} ${CMAKE_CURRENT_SOURCE_DIR}/PackShaders.cmake
  COMMENT "web player shaders.js"
  VERBATIM)

# The page's own modules and index.html, copied beside the shaders (export-web puts
# index.html above player/ in the exported folder).
file(GLOB player_modules CONFIGURE_DEPENDS ${web_dir}/player/*.js)
set(player_copies)
foreach(module ${player_modules})
  get_filename_component(name ${module} NAME)
  add_custom_command(
    OUTPUT ${web_out}/player/${name}
    COMMAND ${CMAKE_COMMAND} -E copy ${module} ${web_out}/player/${name}
    DEPENDS ${module}
    VERBATIM)
  list(APPEND player_copies ${web_out}/player/${name})
endforeach()
add_custom_command(
  OUTPUT ${web_out}/player/index.html
  COMMAND ${CMAKE_COMMAND} -E copy ${web_dir}/player/index.html ${web_out}/player/index.html
  DEPENDS ${web_dir}/player/index.html
  VERBATIM)
# The decoders the core calls for zstd and Draco chunks (web/wasm/src/codecs.js), from the npm
# packages of web/package-lock.json (`npm ci --prefix web`): copied, never downloaded.
set(node_modules ${web_dir}/node_modules)
# Without them the player could not decode a package: no player at all then (export-web
# says where it looked), rather than one that fails in the browser.
foreach(from fzstd/esm/index.mjs draco3d/draco_decoder_nodejs.js draco3d/draco_decoder.wasm)
  if(NOT EXISTS ${node_modules}/${from})
    message(WARNING "web player: ${node_modules}/${from} is missing (run `npm ci --prefix web`, "
                    "which scripts/setup does): the web player is not built")
    return()
  endif()
endforeach()
set(vendor_copies)
foreach(pair "fzstd/esm/index.mjs=vendor/fzstd.mjs"
             "draco3d/draco_decoder_nodejs.js=vendor/draco/draco_decoder.js"
             "draco3d/draco_decoder.wasm=vendor/draco/draco_decoder.wasm")
  string(REPLACE "=" ";" pair "${pair}")
  list(GET pair 0 from)
  list(GET pair 1 to)
  add_custom_command(
    OUTPUT ${web_out}/player/${to}
    COMMAND ${CMAKE_COMMAND} -E copy ${node_modules}/${from} ${web_out}/player/${to}
    DEPENDS ${node_modules}/${from}
    VERBATIM)
  list(APPEND vendor_copies ${web_out}/player/${to})
  get_filename_component(sub ${to} DIRECTORY)
  install(FILES ${web_out}/player/${to} DESTINATION share/tessera/web/player/${sub})
endforeach()
add_custom_target(tessera_web_player ALL DEPENDS ${shaders_js} ${player_copies} ${vendor_copies}
                                                 ${web_out}/player/index.html)

install(FILES ${shaders_js} ${player_copies} ${web_out}/player/index.html
        DESTINATION share/tessera/web/player)
