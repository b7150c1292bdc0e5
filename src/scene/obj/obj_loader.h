#pragma once

#include <map>
#include <string>
#include <vector>

#include "scene/load_limits.h"
#include "scene/scene.h"

namespace radlab {

// Loads a Wavefront .obj file and the .mtl material libraries it names into world-space
// surfaces, as load_gltf does for glTF: one surface for each group or object (`g`, `o`) and
// material, polygons fanned into triangles, normals from the file where every corner of a
// polygon has one, else flat. MTL materials map onto material.h: Kd is the diffuse colour, Ke the
// emitted radiance (W·sr⁻¹·m⁻²), illum 3 and 5 a mirror (of colour Ks), illum 4, 6, 7 and 9 glass
// of index Ni, and d < 1 a partly transmitting surface. Material libraries are read only from
// inside the .obj file's folder; a missing one is a warning, and its faces are grey.
// Messy files load: repeated faces are dropped, and a polygon wound against its neighbours
// (or against its own normals) is turned round. Throws Error naming the file on anything
// malformed (an index out of range, a coordinate that is not finite, a file over the limits);
// appends one line per tolerated oddity to warnings.
Scene load_obj(const std::string& path, std::vector<std::string>* warnings,
               const LoadLimits& limits = {});

// The same from text already in memory (the fuzzer's way in); `path` names it in messages and
// places its folder. With `mtl_files`, material libraries are looked up there by the name the
// .obj gives, not read from disk.
Scene load_obj_from_memory(std::string text, const std::string& path,
                           std::vector<std::string>* warnings, const LoadLimits& limits = {},
                           const std::map<std::string, std::string>* mtl_files = nullptr);

}  // namespace radlab
