#!/usr/bin/env python3
"""Write radlab's Wavefront OBJ test scene (stdlib only, deterministic).

Writes, next to this script:
  cornell_box.obj + .mtl    the measured Cornell box of cornell_box.gltf (make_assets.py), as
                            classic GI test scenes are distributed: Y up, metres, one group a
                            surface, the light's radiance as the MTL's Ke. Turned half a turn
                            about the vertical so that its open side faces +z, where radlab's
                            default view (for a file without a camera) looks from.

Run: python3 assets/make_obj_assets.py
"""
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ beside the assets
import make_assets as cb  # noqa: E402

# x -> 0.556 - x, z -> 0.5592 - z: a rotation (winding and normals keep their sense).
TURN = (0.556, 0.5592)


def turned(quad):
    return [(TURN[0] - x, y, TURN[1] - z) for x, y, z in cb.metres(quad)]


SURFACES = [
    ("light", [cb.LIGHT], "light"),
    ("floor", [cb.FLOOR], "white"),
    ("ceiling", [cb.CEILING], "white"),
    ("back_wall", [cb.BACK_WALL], "white"),
    ("green_wall", [cb.GREEN_WALL], "green"),
    ("red_wall", [cb.RED_WALL], "red"),
    ("short_block", cb.SHORT_BLOCK, "white"),
    ("tall_block", cb.TALL_BLOCK, "white"),
]


def rgb(values):
    return " ".join("%.6f" % v for v in values)


def material_lines(m):
    """MTL for one of make_assets.py's diffuse glTF materials."""
    out = ["newmtl " + m["name"], "Kd " + rgb(m["pbrMetallicRoughness"]["baseColorFactor"][:3]),
           "Ks 0 0 0"]
    if "emissiveFactor" in m:
        strength = m.get("extensions", {}).get("KHR_materials_emissive_strength", {}).get(
            "emissiveStrength", 1.0)
        out.append("Ke " + rgb([c * strength for c in m["emissiveFactor"]]))
    out += ["illum 1", ""]
    return out


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    mtl = ["# The Cornell box's materials (radlab assets/make_obj_assets.py): Kd is the diffuse",
           "# reflectance, Ke the light's radiance in W/(sr m^2).", ""]
    for m in (cb.LIGHT_MAT, cb.WHITE, cb.RED, cb.GREEN):
        mtl += material_lines(m)
    with open(os.path.join(here, "cornell_box.mtl"), "w", newline="\n") as f:
        f.write("\n".join(mtl))

    obj = ["# The measured Cornell box (radlab assets/make_obj_assets.py), metres, Y up,",
           "# open towards +z.", "mtllib cornell_box.mtl"]
    vertices = normals = 0
    for name, quads, material in SURFACES:
        obj += ["", "g " + name, "usemtl " + material]
        for q in quads:
            q = turned(q)
            obj += ["v " + rgb(v) for v in q]
            obj.append("vn " + rgb(cb.newell(q)))
            normals += 1
            obj.append("f " + " ".join("%d//%d" % (vertices + k + 1, normals) for k in range(4)))
            vertices += 4
    with open(os.path.join(here, "cornell_box.obj"), "w", newline="\n") as f:
        f.write("\n".join(obj) + "\n")


if __name__ == "__main__":
    main()
