# radiosity: meshing, form factors and solvers. No GL, no Embree: ray queries come through
# scene/ray_queries.h, the GPU hemicube plugs in through radiosity/form_factors.h.
add_library(radlab_radiosity
  adaptive_mesh.cpp
  element_geometry.cpp
  elements_across_geometry.cpp
  element_textures.cpp
  cluster_tree.cpp
  covered_elements.cpp
  display_normals.cpp
  display_textures.cpp
  form_factors.cpp
  gather_filter.cpp
  gathering_solvers.cpp
  grouped_shading.cpp
  hemicube_column_correction.cpp
  hierarchical_solver.cpp
  link_form_factor.cpp
  indirect_radiosity.cpp
  patch_gauss_seidel.cpp
  polygon_form_factor.cpp
  punctual_lights.cpp
  radiosity_mesh.cpp
  radiosity_result.cpp
  sky_light.cpp
  solve_run.cpp
  solver_state.cpp
  southwell_solver.cpp
  translucent_mesh.cpp
)
target_link_libraries(radlab_radiosity PUBLIC radlab_scene PRIVATE TBB::tbb Eigen3::Eigen)
