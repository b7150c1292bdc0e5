// tinyobjloader's implementation compiled into the OBJ fuzzer from Debian's header, so that
// libFuzzer sees coverage inside the parser and ASan and UBSan check it (the packaged
// libtinyobjloader.so is neither). The executable's definitions take precedence over the shared
// library's; both come from the same header, so the types agree.
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>
