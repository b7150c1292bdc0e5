cmake_minimum_required(VERSION 3.22)
project(radlab VERSION 0.1.0 LANGUAGES C CXX)

# radlab: an interactive viewer for watching radiosity converge.
# Every dependency is a Debian 12 package, found with find_package or pkg-config; nothing is
# vendored. Each folder under src/ is its own library so the dependency order
#   core <- scene <- {radiosity, raytrace} <- gl <- app
# is enforced by the linker, not by convention.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RADLAB_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RADLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RADLAB_FUZZ "Build the libFuzzer target for the scene loader (clang only; .ci/fuzz.sh)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(RADLAB_SANITIZE)
  # Every finding is fatal, so a test that trips a sanitizer fails.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
  # -O1 and line tables only (after the build type's -O2 -g, so these win), as ASan's own
  # documentation suggests: the instrumented unity units compile 2.3 times faster (the scene
  # tests' largest: 145 s -> 62 s), which took CI's sanitizer build from 11 to about 5 minutes.
  add_compile_options(-O1 -g1)
endif()

if(RADLAB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RADLAB_FUZZ needs clang (CXX=clang++), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  # Coverage for libFuzzer and ASan + UBSan everywhere; only the fuzzer links libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

find_package(PkgConfig REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(OpenEXR CONFIG REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(tinyobjloader CONFIG REQUIRED)
# Draco and meshoptimizer decode compressed glTF geometry (KHR_draco_mesh_compression,
# EXT_meshopt_compression).
find_package(draco CONFIG REQUIRED)
find_package(meshoptimizer CONFIG REQUIRED)
# Debian's static libdraco also holds its transcoder's glTF and mesh-file code, with a tinygltf
# and an stb_image of its own compiled in. Linked as it is, the linker pulls those members in to
# satisfy libtinygltf.so's references to stb, and then they stand in for the real tinygltf (of
# another version: the loader crashes). radlab links a copy of the archive without them, so that
# a member it did need would fail the link loudly instead.
get_target_property(RADLAB_DRACO_ARCHIVE draco::draco_static LOCATION)
set(RADLAB_DRACO_CODEC ${CMAKE_BINARY_DIR}/draco/libdraco_codec.a)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/draco)
file(COPY_FILE ${RADLAB_DRACO_ARCHIVE} ${RADLAB_DRACO_CODEC})
execute_process(COMMAND ${CMAKE_AR} d ${RADLAB_DRACO_CODEC} tiny_gltf_utils.cc.o gltf_decoder.cc.o
                        gltf_encoder.cc.o gltf_utils.cc.o mesh_io.cc.o scene_io.cc.o
                OUTPUT_QUIET ERROR_QUIET)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${RADLAB_DRACO_ARCHIVE})
get_target_property(RADLAB_DRACO_INCLUDES draco::draco_static INTERFACE_INCLUDE_DIRECTORIES)
add_library(radlab_draco_codec STATIC IMPORTED)
set_target_properties(radlab_draco_codec PROPERTIES IMPORTED_LOCATION ${RADLAB_DRACO_CODEC}
                      INTERFACE_INCLUDE_DIRECTORIES "${RADLAB_DRACO_INCLUDES}")
find_package(glfw3 3.3 REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(OSMesa REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(stb REQUIRED IMPORTED_TARGET stb)
find_package(PNG REQUIRED)
pkg_check_modules(imgui REQUIRED IMPORTED_TARGET imgui)
find_package(embree 3.13 CONFIG REQUIRED)
find_package(TBB CONFIG REQUIRED)
find_package(Eigen3 3.3 CONFIG REQUIRED)
find_program(GLAD_EXECUTABLE glad REQUIRED)

add_subdirectory(src/core)
add_subdirectory(src/scene)
add_subdirectory(src/radiosity)
add_subdirectory(src/raytrace)
add_subdirectory(src/gl)
add_subdirectory(src/app)

if(RADLAB_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(RADLAB_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
