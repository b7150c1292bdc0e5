# gl: everything that touches OpenGL, GLFW or OSMesa lives here, behind headers that expose
# no GL types to the rest of radlab.

# The GL loader: glad 2, generated at configure time by Debian's python3-glad from the
# Khronos XML it ships (--reproducible: no download). It serves both contexts, since it loads
# through whichever GetProcAddress the context provides (OSMesa's or GLFW's).
set(RADLAB_GLAD_DIR ${CMAKE_CURRENT_BINARY_DIR}/glad)
if(NOT EXISTS ${RADLAB_GLAD_DIR}/src/gl.c)
  execute_process(
    COMMAND ${GLAD_EXECUTABLE} --quiet --reproducible --api gl:core=4.5
            --out-path ${RADLAB_GLAD_DIR} c
    RESULT_VARIABLE glad_result
    OUTPUT_QUIET ERROR_VARIABLE glad_errors)
  if(NOT glad_result EQUAL 0 OR NOT EXISTS ${RADLAB_GLAD_DIR}/src/gl.c)
    message(FATAL_ERROR "glad failed to generate the GL loader: ${glad_errors}")
  endif()
endif()
add_library(radlab_glad STATIC ${RADLAB_GLAD_DIR}/src/gl.c)
target_include_directories(radlab_glad SYSTEM PUBLIC ${RADLAB_GLAD_DIR}/include)
set_target_properties(radlab_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Shaders are GLSL files under shaders/, embedded at build time so the binary runs from anywhere.
file(GLOB RADLAB_SHADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.vert
     ${PROJECT_SOURCE_DIR}/shaders/*.frag ${PROJECT_SOURCE_DIR}/shaders/*.comp)
set(RADLAB_EMBEDDED_SHADERS ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
add_custom_command(
  OUTPUT ${RADLAB_EMBEDDED_SHADERS}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${RADLAB_EMBEDDED_SHADERS} "-DSHADERS=${RADLAB_SHADERS}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${RADLAB_SHADERS} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding GLSL shaders"
  VERBATIM)

add_library(radlab_gl
  gl_context.cpp
  gl_object_census.cpp
  gui_overlay.cpp
  headless_renderer.cpp
  hemicube_form_factors.cpp
  pixel_lights.cpp
  render_targets.cpp
  renderer.cpp
  renderer_textures.cpp
  shader_program.cpp
  window.cpp
  ${RADLAB_EMBEDDED_SHADERS}
)
target_include_directories(radlab_gl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# OSMesa's header only: the library is opened at run time, on first use (gl_context.cpp), so
# that processes which never make a headless context do not load Mesa and LLVM at start.
target_include_directories(radlab_gl SYSTEM PRIVATE ${OSMesa_INCLUDE_DIRS})
target_link_libraries(radlab_gl
  PUBLIC radlab_scene radlab_radiosity
  PRIVATE radlab_glad glfw PkgConfig::imgui ${CMAKE_DL_LIBS} Threads::Threads)
