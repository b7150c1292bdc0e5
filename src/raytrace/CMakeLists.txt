# raytrace: Embree lives here and nowhere else. For now, the ray queries (scene/ray_queries.h)
# that the radiosity solver's ray-cast form factors use.
add_library(radlab_raytrace
  embree_ray_queries.cpp
)
target_link_libraries(radlab_raytrace PUBLIC radlab_scene PRIVATE embree)
