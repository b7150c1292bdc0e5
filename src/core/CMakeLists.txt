# core: plain data and free functions shared by every other library (images, errors).
# It never includes GL, tinygltf, Embree or ImGui.
add_library(radlab_core
  display_transform.cpp
  image_compare.cpp
  image_error.cpp
  image_io.cpp
  thread_pool.cpp
)
target_include_directories(radlab_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(radlab_core
  PUBLIC glm::glm
  PRIVATE PkgConfig::stb PNG::PNG OpenEXR::OpenEXR TBB::tbb Threads::Threads)
