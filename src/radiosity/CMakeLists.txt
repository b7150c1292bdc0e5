# radiosity: meshing/ (patches, elements, their refinement), form_factors/ (the back-end seam and
# the analytic kernels), solvers/ (Southwell, Jacobi, Gauss–Seidel, hierarchical), lights/ (point
# lights, sky and sun as sources); the solution's display and the gather's filter at the top. No GL, no Embree: ray queries come through
# scene/ray_queries.h, the GPU hemicube plugs in through radiosity/form_factors/form_factors.h.
add_library(radlab_radiosity
  meshing/adaptive_mesh.cpp
  meshing/contact_cuts.cpp
  meshing/element_geometry.cpp
  meshing/elements_across_geometry.cpp
  meshing/element_textures.cpp
  solvers/cluster_tree.cpp
  meshing/covered_elements.cpp
  display_normals.cpp
  display_textures.cpp
  form_factors/form_factors.cpp
  gather_filter.cpp
  solvers/gathering_solvers.cpp
  grouped_shading.cpp
  form_factors/hemicube_column_correction.cpp
  solvers/hierarchical_solver.cpp
  form_factors/link_form_factor.cpp
  indirect_radiosity.cpp
  solvers/patch_gauss_seidel.cpp
  form_factors/polygon_form_factor.cpp
  lights/punctual_lights.cpp
  meshing/radiosity_mesh.cpp
  radiosity_result.cpp
  lights/sky_light.cpp
  solvers/solve_run.cpp
  solvers/solver_state.cpp
  solvers/southwell_solver.cpp
  meshing/translucent_mesh.cpp
)
target_link_libraries(radlab_radiosity PUBLIC radlab_scene PRIVATE TBB::tbb Eigen3::Eigen)
