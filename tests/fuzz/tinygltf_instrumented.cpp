// tinygltf's implementation compiled into the fuzzer from Debian's header, so that libFuzzer
// sees coverage inside the parser and ASan checks its memory accesses (the packaged
// libtinygltf.so is neither). The executable's definitions take precedence over the shared
// library's; both come from the same header, so the types agree. Images are never decoded
// (the loader installs its own image callback), hence no stb.
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#include <tiny_gltf.h>
