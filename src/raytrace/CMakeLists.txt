# raytrace: Embree lives here and nowhere else (only in this folder's .cpp files; the headers
# are Embree-free). The ray queries behind scene/ray_queries.h that the radiosity solver's
# ray-cast form factors use, and the Whitted and path tracers (tracers/, with the tile renderer)
# and their direct light (lights/). No GL.
add_library(radlab_raytrace
  lights/area_lights.cpp
  csg_intersect.cpp
  lights/direct_light.cpp
  pixel_light_shares.cpp
  embree_ray_queries.cpp
  tracers/path_tracer.cpp
  tracers/gouraud_frame.cpp
  tracers/progressive_trace.cpp
  spectrum.cpp
  tracers/tile_renderer.cpp
  trace_params.cpp
  trace_scene.cpp
  vertex_gather.cpp
  tracers/whitted_dispersion.cpp
  tracers/whitted_tracer.cpp
  tracers/irradiance_cache.cpp
  tracers/first_gather_cache.cpp
)
target_link_libraries(radlab_raytrace PUBLIC radlab_scene PRIVATE embree TBB::tbb)
# The tracers' square roots need no errno: without it they are single instructions.
target_compile_options(radlab_raytrace PRIVATE -fno-math-errno)
