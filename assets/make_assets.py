#!/usr/bin/env python3
"""Generate radlab's test scenes as glTF 2.0 files (stdlib only, deterministic).

Writes, next to this script:
  cornell_box.gltf          the measured Cornell box (shared/reference/cornell-box.md), metres
  furnace.gltf              closed unit cube, inward normals; analytic L = Le/(1-rho) = 2
  cornell_mirror_glass.gltf Cornell box with a mirror tall block and a glass sphere
  cornell_mirror_sphere.gltf the same, the glass sphere traced as an exact sphere
  cornell_lampshade.gltf    Cornell box with a paper lampshade (diffuse transmission) round the light
  water_drop.gltf           Descartes' rainbow: a curtain of dispersive water drops, the sun behind the eye
  cornell_csg.gltf          the Cornell box with CSG: a die (a rounded cube minus sphere pips) on
                            the short block and a glass lens (two spheres' intersection)

Run: python3 assets/make_assets.py
"""
import base64
import json
import math
import os
import struct

MM = 0.001  # the reference data is in millimetres

# Cornell box quads (mm), vertex order as published: normals point into the room.
LIGHT = [(343.0, 548.7, 227.0), (343.0, 548.7, 332.0), (213.0, 548.7, 332.0), (213.0, 548.7, 227.0)]
# ^ lowered 0.1 mm below the ceiling (548.8) to avoid coplanar overlap.
FLOOR = [(552.8, 0, 0), (0, 0, 0), (0, 0, 559.2), (549.6, 0, 559.2)]
CEILING = [(556.0, 548.8, 0), (556.0, 548.8, 559.2), (0, 548.8, 559.2), (0, 548.8, 0)]
BACK_WALL = [(549.6, 0, 559.2), (0, 0, 559.2), (0, 548.8, 559.2), (556.0, 548.8, 559.2)]
GREEN_WALL = [(0, 0, 559.2), (0, 0, 0), (0, 548.8, 0), (0, 548.8, 559.2)]
RED_WALL = [(552.8, 0, 0), (549.6, 0, 559.2), (556.0, 548.8, 559.2), (556.0, 548.8, 0)]
SHORT_BLOCK = [  # top first, then four sides; normals point out of the block
    [(130, 165, 65), (82, 165, 225), (240, 165, 272), (290, 165, 114)],
    [(290, 0, 114), (290, 165, 114), (240, 165, 272), (240, 0, 272)],
    [(130, 0, 65), (130, 165, 65), (290, 165, 114), (290, 0, 114)],
    [(82, 0, 225), (82, 165, 225), (130, 165, 65), (130, 0, 65)],
    [(240, 0, 272), (240, 165, 272), (82, 165, 225), (82, 0, 225)],
]
TALL_BLOCK = [
    [(423, 330, 247), (265, 330, 296), (314, 330, 456), (472, 330, 406)],
    [(423, 0, 247), (423, 330, 247), (472, 330, 406), (472, 0, 406)],
    [(472, 0, 406), (472, 330, 406), (314, 330, 456), (314, 0, 456)],
    [(314, 0, 456), (314, 330, 456), (265, 330, 296), (265, 0, 296)],
    [(265, 0, 296), (265, 330, 296), (423, 330, 247), (423, 0, 247)],
]

# Materials: Mitsuba 3 cornell_box() linear-RGB reflectances.
def diffuse(name, rgb, **extra):
    m = {"name": name, "pbrMetallicRoughness": {
        "baseColorFactor": list(rgb) + [1.0], "metallicFactor": 0.0, "roughnessFactor": 1.0}}
    m.update(extra)
    return m

WHITE = diffuse("white", (0.885809, 0.698859, 0.666422))
RED = diffuse("red", (0.570068, 0.0430135, 0.0443706))
GREEN = diffuse("green", (0.105421, 0.37798, 0.076425))
LIGHT_MAT = diffuse("light", (0.78, 0.78, 0.78), emissiveFactor=[1.0, 0.760716, 0.367302],
                    extensions={"KHR_materials_emissive_strength": {"emissiveStrength": 18.387}})
MIRROR = {"name": "mirror", "pbrMetallicRoughness": {
    "baseColorFactor": [0.95, 0.95, 0.95, 1.0], "metallicFactor": 1.0, "roughnessFactor": 0.0}}
GLASS = {"name": "glass", "pbrMetallicRoughness": {
    "baseColorFactor": [1.0, 1.0, 1.0, 1.0], "metallicFactor": 0.0, "roughnessFactor": 0.0},
    "extensions": {"KHR_materials_transmission": {"transmissionFactor": 1.0},
                   "KHR_materials_ior": {"ior": 1.5}}}
WATER = {"name": "water", "pbrMetallicRoughness": {
    "baseColorFactor": [1.0, 1.0, 1.0, 1.0], "metallicFactor": 0.0, "roughnessFactor": 0.0},
    "extensions": {"KHR_materials_transmission": {"transmissionFactor": 1.0},
                   "KHR_materials_ior": {"ior": 1.333},
                   # 20 / V_d, water's Abbe number V_d = 55.7
                   "KHR_materials_dispersion": {"dispersion": 20.0 / 55.7}}}
# White, so that the bows show the spectrum as the colour matching functions see it.
SUN = diffuse("sun", (0.0, 0.0, 0.0), emissiveFactor=[1.0, 1.0, 1.0],
              extensions={"KHR_materials_emissive_strength": {"emissiveStrength": 50.0}})
# Paper: KHR_materials_diffuse_transmission sends 60 % of the diffuse light through, warmed
# (rho = base * 0.4, tau = 0.6 * colour: the transmitted colour does not take the base colour).
PAPER = diffuse("paper", (0.9, 0.88, 0.82), extensions={"KHR_materials_diffuse_transmission": {
    "diffuseTransmissionFactor": 0.6, "diffuseTransmissionColorFactor": [1.0, 0.82, 0.55]}})
# The shade: four sides and a bottom round the ceiling light (x 213..343, z 227..332 mm),
# hanging from the ceiling (y 548.8) down to y 400; normals point out of the shade.
def shade_quads(x0=180.0, x1=376.0, z0=195.0, z1=364.0, y0=400.0, y1=548.8):
    return [
        [(x0, y0, z0), (x1, y0, z0), (x1, y0, z1), (x0, y0, z1)],  # bottom, facing -y
        [(x0, y0, z0), (x0, y1, z0), (x1, y1, z0), (x1, y0, z0)],  # front, facing -z
        [(x1, y0, z1), (x1, y1, z1), (x0, y1, z1), (x0, y0, z1)],  # back, facing +z
        [(x0, y0, z1), (x0, y1, z1), (x0, y1, z0), (x0, y0, z0)],  # facing -x
        [(x1, y0, z0), (x1, y1, z0), (x1, y1, z1), (x1, y0, z1)],  # facing +x
    ]
SPHERE = {"radlab": {"sphere": True}}  # node extras: the ray tracer traces an exact sphere
FURNACE = diffuse("furnace", (0.5, 0.5, 0.5), emissiveFactor=[1.0, 1.0, 1.0])
# Parallel plates: a black emitter and a receiver of rho = 0.5 (B = rho * E * F, Howell C-11).
BLACK_EMITTER = diffuse("emitter", (0.0, 0.0, 0.0), emissiveFactor=[1.0, 1.0, 1.0])
HALF_GREY = diffuse("receiver", (0.5, 0.5, 0.5))

# Vector helpers.
def sub(a, b): return tuple(x - y for x, y in zip(a, b))
def dot(a, b): return sum(x * y for x, y in zip(a, b))
def cross(a, b): return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
def unit(a):
    n = math.sqrt(dot(a, a))
    return tuple(x / n + 0.0 for x in a)  # + 0.0 turns -0.0 into 0.0
def mean(pts): return tuple(sum(c) / len(pts) for c in zip(*pts))

def newell(quad):
    """Newell normal: well defined for the slightly non-planar red wall."""
    n = [0.0, 0.0, 0.0]
    for i, a in enumerate(quad):
        b = quad[(i + 1) % len(quad)]
        n[0] += (a[1] - b[1]) * (a[2] + b[2])
        n[1] += (a[2] - b[2]) * (a[0] + b[0])
        n[2] += (a[0] - b[0]) * (a[1] + b[1])
    n = unit(n)
    if dot(n, cross(sub(quad[1], quad[0]), sub(quad[2], quad[0]))) < 0:
        n = tuple(-x for x in n)  # keep the right-hand-rule orientation of v0 v1 v2
    return n

def flat_mesh(quads):
    """Quads -> (positions, normals, indices); each quad gets its own 4 vertices."""
    pos, nrm, idx = [], [], []
    for q in quads:
        base, n = len(pos), newell(q)
        pos += q
        nrm += [n] * 4
        idx += [base, base + 1, base + 2, base, base + 2, base + 3]
    return pos, nrm, idx

def sphere_mesh(centre, radius, segments=32, rings=16):
    """UV sphere, smooth outward normals, triangle fans at the poles (no degenerates)."""
    dirs = [(0.0, 1.0, 0.0)]
    for i in range(1, rings):
        t = math.pi * i / rings
        for j in range(segments):
            p = 2 * math.pi * j / segments
            dirs.append((math.sin(t) * math.cos(p), math.cos(t), math.sin(t) * math.sin(p)))
    dirs.append((0.0, -1.0, 0.0))
    ring = lambda i, j: 1 + (i - 1) * segments + j % segments  # vertex of ring i (1..rings-1)
    south = len(dirs) - 1
    idx = []
    for j in range(segments):
        idx += [0, ring(1, j + 1), ring(1, j)]  # north fan
        for i in range(1, rings - 1):
            a, b, c, d = ring(i, j), ring(i, j + 1), ring(i + 1, j + 1), ring(i + 1, j)
            idx += [a, b, c, a, c, d]
        idx += [south, ring(rings - 1, j), ring(rings - 1, j + 1)]  # south fan
    pos = [tuple(c + radius * d for c, d in zip(centre, n)) for n in dirs]
    for k in range(0, len(idx), 3):  # every triangle must face outward (CCW from outside)
        a, b, c = (pos[v] for v in idx[k:k + 3])
        assert dot(cross(sub(b, a), sub(c, a)), sub(mean([a, b, c]), centre)) > 0
    return pos, dirs, idx

def f32_repr(x):
    """Shortest decimal that round-trips to the same float32 (so min/max match the data)."""
    f = struct.unpack("<f", struct.pack("<f", x))[0]
    for p in range(1, 18):
        s = float("%.*g" % (p, f))
        if struct.pack("<f", s) == struct.pack("<f", f):
            return s
    return f

class Gltf:
    def __init__(self):
        self.blob = bytearray()
        self.doc = {"asset": {"version": "2.0", "generator": "radlab assets/make_assets.py"},
                    "scene": 0, "scenes": [{"nodes": []}], "nodes": [], "meshes": [],
                    "materials": [], "accessors": [], "bufferViews": [], "buffers": []}
        self.mat_index = {}

    def _view(self, data, target):
        while len(self.blob) % 4:  # 4-byte alignment for every bufferView
            self.blob.append(0)
        self.doc["bufferViews"].append({"buffer": 0, "byteOffset": len(self.blob),
                                        "byteLength": len(data), "target": target})
        self.blob += data
        return len(self.doc["bufferViews"]) - 1

    def _accessor(self, acc):
        self.doc["accessors"].append(acc)
        return len(self.doc["accessors"]) - 1

    def _vec3(self, vs, with_bounds):
        data = b"".join(struct.pack("<3f", *v) for v in vs)
        acc = {"bufferView": self._view(data, 34962), "componentType": 5126,
               "count": len(vs), "type": "VEC3"}
        if with_bounds:
            acc["min"] = [f32_repr(min(v[k] for v in vs)) for k in range(3)]
            acc["max"] = [f32_repr(max(v[k] for v in vs)) for k in range(3)]
        return self._accessor(acc)

    def material(self, mat):
        if mat["name"] not in self.mat_index:
            self.mat_index[mat["name"]] = len(self.doc["materials"])
            self.doc["materials"].append(mat)
        return self.mat_index[mat["name"]]

    def _mesh(self, name, mesh, mat):
        """Appends a one-primitive mesh (positions, normals, 16-bit indices); its index."""
        pos, nrm, idx = mesh
        ibuf = struct.pack("<%dH" % len(idx), *idx)
        prim = {"attributes": {"POSITION": self._vec3(pos, True), "NORMAL": self._vec3(nrm, False)},
                "indices": self._accessor({"bufferView": self._view(ibuf, 34963), "componentType": 5123,
                                           "count": len(idx), "type": "SCALAR"}),
                "material": self.material(mat), "mode": 4}
        self.doc["meshes"].append({"name": name, "primitives": [prim]})
        return len(self.doc["meshes"]) - 1

    def surface(self, name, mesh, mat, extras=None):
        node = {"name": name, "mesh": self._mesh(name, mesh, mat)}
        if extras is not None:
            node["extras"] = extras
        self._node(node)

    def instances(self, name, mesh, mat, translations, extras=None):
        """One mesh, a node for each translation (name_0, name_1, ...)."""
        index = self._mesh(name, mesh, mat)
        for k, t in enumerate(translations):
            node = {"name": "%s_%d" % (name, k), "mesh": index,
                    "translation": [round(c, 5) for c in t]}
            if extras is not None:
                node["extras"] = extras
            self._node(node)

    def camera(self, pos, yfov, rotation=(0.0, 1.0, 0.0, 0.0)):
        # rotation [0,1,0,0] = 180 deg about +y: local -Z (view direction) becomes world +z.
        self.doc["cameras"] = [{"type": "perspective", "perspective": {
            "yfov": yfov, "aspectRatio": 1.0, "znear": 0.01, "zfar": 100.0}}]
        self._node({"name": "camera", "camera": 0, "rotation": list(rotation),
                    "translation": list(pos)})

    def _node(self, node):
        self.doc["nodes"].append(node)
        self.doc["scenes"][0]["nodes"].append(len(self.doc["nodes"]) - 1)

    def write(self, path, compact_nodes=False):
        exts = sorted({e for m in self.doc["materials"] for e in m.get("extensions", {})})
        if exts:
            self.doc["extensionsUsed"] = exts
        while len(self.blob) % 4:
            self.blob.append(0)
        self.doc["buffers"] = [{"byteLength": len(self.blob), "uri": "data:application/octet-stream;base64,"
                                + base64.b64encode(bytes(self.blob)).decode("ascii")}]
        nodes = self.doc["nodes"]
        if compact_nodes:  # a node a line: thousands of them stay a readable, modest file
            self.doc["nodes"] = "@NODES@"
        text = json.dumps(self.doc, indent=1)
        self.doc["nodes"] = nodes
        if compact_nodes:
            text = text.replace('"@NODES@"', "[\n" + ",\n".join(
                "  " + json.dumps(n, separators=(",", ":")) for n in nodes) + "\n ]")
        with open(path, "w", newline="\n") as f:
            f.write(text + "\n")

def metres(quad): return [tuple(c * MM for c in v) for v in quad]

def check_cornell():
    """Room surfaces face the room centre, block faces face out, the light faces down."""
    centre = (0.278, 0.2744, 0.2796)
    for q in (FLOOR, CEILING, BACK_WALL, GREEN_WALL, RED_WALL, LIGHT):
        q = metres(q)
        assert dot(newell(q), sub(centre, mean(q))) > 0
    assert newell(LIGHT)[1] < -0.999999
    for block in (SHORT_BLOCK, TALL_BLOCK):
        c = mean([v for q in block for v in q])
        for q in block:
            assert dot(newell(q), sub(mean(q), c)) > 0

def cornell(g, tall_material):
    g.surface("light", flat_mesh([metres(LIGHT)]), LIGHT_MAT)
    g.surface("floor", flat_mesh([metres(FLOOR)]), WHITE)
    g.surface("ceiling", flat_mesh([metres(CEILING)]), WHITE)
    g.surface("back_wall", flat_mesh([metres(BACK_WALL)]), WHITE)
    g.surface("green_wall", flat_mesh([metres(GREEN_WALL)]), GREEN)
    g.surface("red_wall", flat_mesh([metres(RED_WALL)]), RED)
    g.surface("short_block", flat_mesh([metres(q) for q in SHORT_BLOCK]), WHITE)
    g.surface("tall_block", flat_mesh([metres(q) for q in TALL_BLOCK]), tall_material)

def main():
    here = os.path.dirname(os.path.abspath(__file__))
    check_cornell()
    cam_fov = 2 * math.atan(0.0125 / 0.035)  # 35 mm lens on 25 mm film: 39.3077 deg

    g = Gltf()
    cornell(g, WHITE)
    g.camera((0.278, 0.273, -0.800), cam_fov)
    g.write(os.path.join(here, "cornell_box.gltf"))

    # Furnace: inward normals (right-hand rule), one grey emitter; L = 1/(1-0.5) = 2.
    cube = {
        "floor": [(0, 0, 0), (0, 0, 1), (1, 0, 1), (1, 0, 0)],
        "ceiling": [(0, 1, 0), (1, 1, 0), (1, 1, 1), (0, 1, 1)],
        "wall_x0": [(0, 0, 0), (0, 1, 0), (0, 1, 1), (0, 0, 1)],
        "wall_x1": [(1, 0, 0), (1, 0, 1), (1, 1, 1), (1, 1, 0)],
        "wall_z0": [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)],
        "wall_z1": [(0, 0, 1), (0, 1, 1), (1, 1, 1), (1, 0, 1)],
    }
    g = Gltf()
    for name, q in cube.items():
        q = [tuple(float(c) for c in v) for v in q]
        assert dot(newell(q), sub((0.5, 0.5, 0.5), mean(q))) > 0
        g.surface(name, flat_mesh([q]), FURNACE, extras=analytic(2.0))
    g.camera((0.5, 0.5, 0.05), 1.2)
    g.write(os.path.join(here, "furnace.gltf"))

    # Mirror tall block plus a glass sphere resting on the short block's top (y = 0.165).
    g = Gltf()
    cornell(g, MIRROR)
    g.surface("glass_sphere", sphere_mesh((0.185, 0.165 + 0.09, 0.169), 0.09), GLASS)
    g.camera((0.278, 0.273, -0.800), cam_fov)
    g.write(os.path.join(here, "cornell_mirror_glass.gltf"))

    # The same, the sphere flagged for the ray tracer (radiosity still meshes it).
    g = Gltf()
    cornell(g, MIRROR)
    g.surface("glass_sphere", sphere_mesh((0.185, 0.165 + 0.09, 0.169), 0.09), GLASS, SPHERE)
    g.camera((0.278, 0.273, -0.800), cam_fov)
    g.write(os.path.join(here, "cornell_mirror_sphere.gltf"))

    # A paper lampshade round the light: the room is lit through it (diffuse transmission).
    g = Gltf()
    cornell(g, WHITE)
    quads = shade_quads()
    centre = mean([v for q in quads for v in q])
    for q in quads:
        assert dot(newell(q), sub(mean(q), centre)) > 0
    g.surface("lampshade", flat_mesh([metres(q) for q in quads]), PAPER)
    g.camera((0.278, 0.273, -0.800), cam_fov)
    g.write(os.path.join(here, "cornell_lampshade.gltf"))

    parallel_plates(here)
    water_drop(here)
    cornell_csg(here)

def csg_node(name, material, tree, translation, rotation=(0.0, 0.0, 0.0, 1.0), scale=1.0,
             resolution=None):
    """A node with no mesh whose extras declare a CSG solid (radlab's schema, gltf_csg.h)."""
    extras = {"material": material, "csg": tree}
    if resolution is not None:
        extras["resolution"] = resolution
    return {"name": name, "translation": list(translation), "rotation": list(rotation),
            "scale": [scale] * 3, "extras": {"radlab": extras}}

def die_tree(body, pips):
    """A unit die about the origin: a cube rounded by a sphere, minus 21 spherical pips (opposite
    faces add up to seven: +y 1, -y 6, +x 2, -x 5, +z 3, -z 4)."""
    q = 0.25
    layouts = {1: [(0, 0)], 2: [(-q, -q), (q, q)], 3: [(-q, -q), (0, 0), (q, q)],
               4: [(-q, -q), (-q, q), (q, -q), (q, q)],
               5: [(-q, -q), (-q, q), (0, 0), (q, -q), (q, q)],
               6: [(-q, -q), (-q, 0), (-q, q), (q, -q), (q, 0), (q, q)]}
    faces = {1: (1, 1), 6: (1, -1), 2: (0, 1), 5: (0, -1), 3: (2, 1), 4: (2, -1)}
    holes = []
    for count, (axis, side) in faces.items():
        a, b = [k for k in range(3) if k != axis]
        for u, v in layouts[count]:
            c = [0.0, 0.0, 0.0]
            c[axis] = side * 0.54  # the pip's centre just outside the face: a dimple 0.05 deep
            c[a], c[b] = u, v
            holes.append({"sphere": {"center": c, "radius": 0.09, "material": pips}})
    rounded = {"intersection": [{"box": {"min": [-0.5] * 3, "max": [0.5] * 3}},
                                {"sphere": {"center": [0.0, 0.0, 0.0], "radius": 0.75}}]}
    return {"difference": [rounded] + holes}

def cornell_csg(here):
    # The die, 8 cm, turned 25 degrees on the short block's top (y = 0.165); the lens, two
    # spheres of radius 25 cm intersected (2.4 cm thick, 15 cm across, f = R / (2 (n - 1)) =
    # 25 cm), standing on the floor in front of the tall block, facing the camera.
    g = Gltf()
    cornell(g, WHITE)
    body = g.material(diffuse("die", (0.8, 0.8, 0.78)))
    pips = g.material(diffuse("pips", (0.02, 0.02, 0.02)))
    glass = g.material(GLASS)
    turn = math.radians(25.0)
    g._node(csg_node("die", body, die_tree(body, pips), (0.186, 0.165 + 0.04, 0.169),
                     (0.0, math.sin(turn / 2), 0.0, math.cos(turn / 2)), 0.08, resolution=32))
    radius, half_thickness = 0.25, 0.012
    aperture = math.sqrt(radius ** 2 - (radius - half_thickness) ** 2)
    lens = {"intersection": [{"sphere": {"center": [0.0, 0.0, radius - half_thickness], "radius": radius}},
                             {"sphere": {"center": [0.0, 0.0, half_thickness - radius], "radius": radius}}]}
    g._node(csg_node("lens", glass, lens, (0.40, aperture + 0.002, 0.16), resolution=24))
    g.camera((0.278, 0.273, -0.800), 2 * math.atan(0.0125 / 0.035))
    g.write(os.path.join(here, "cornell_csg.gltf"))

def water_drop(here):
    # Descartes (1637): sunlight entering a drop of water leaves it, after one reflection inside,
    # at most 42 degrees from the antisolar point (the point opposite the sun), and after two at
    # least 51 degrees from it; the index varies with wavelength (KHR_materials_dispersion, V_d
    # 55.7), so each colour's bow lies at its own angle: red outside on the primary, inside on
    # the secondary, and between the bows no singly or doubly reflected light at all (Alexander's
    # dark band). A tracer only finds the sun along paths that end on it, so the scene is a
    # curtain of drops (hexagonal, jittered, exact spheres, 0.17 degrees across: about a pixel
    # of a 300 x 150 view, so that a pixel's samples see whole drops, as an eye sees a real
    # rainbow's mist) 1 unit in front of the eye, the camera's view centred 47 degrees from the
    # antisolar point (the image spans about 37-57 degrees from it vertically, the bows arcs
    # about it), and the sun a disk of 1.5 degrees' angular radius (the real one's is 0.27: a
    # smaller sun lets fewer samples find it, a larger one blurs the bows as much) 40 units
    # behind the eye: far enough that it is at nearly the same angle from every drop (up to 0.5
    # degrees' parallax, which the tests take out), near enough that the tracers' offset
    # epsilon (1e-5 of the scene's size) stays a small part of a drop. Each drop shows the
    # sun's glint where its own angle puts one; their sum is the bows.
    view_off = math.radians(47.0)
    sun_dir = (0.0, math.sin(view_off), math.cos(view_off))  # from the eye towards the sun
    sun_dist, sun_radius = 40.0, 40.0 * math.tan(math.radians(1.5))
    centre = tuple(sun_dist * x for x in sun_dir)
    facing = tuple(-x for x in sun_dir)  # the disk faces the drops
    u = (1.0, 0.0, 0.0)
    v = cross(facing, u)
    rim = [tuple(c + sun_radius * (math.cos(a) * x + math.sin(a) * y) for c, x, y in zip(centre, u, v))
           for a in (2 * math.pi * k / 48 for k in range(48))]
    if dot(newell(rim), facing) < 0:
        rim.reverse()
    pos = [centre] + rim
    idx = []
    for k in range(48):
        idx += [0, 1 + k, 1 + (k + 1) % 48]
    a, b, c = pos[idx[0]], pos[idx[1]], pos[idx[2]]
    assert dot(cross(sub(b, a), sub(c, a)), facing) > 0  # counter-clockwise seen from the drops
    g = Gltf()
    g.surface("sun", (pos, [facing] * len(pos), idx), SUN)
    radius, spacing = 0.0015, 0.0048
    seed = [12345]
    def jitter():  # a small LCG: the same drops on every run
        seed[0] = (seed[0] * 1103515245 + 12345) % 2147483648
        return seed[0] / 2147483648.0 - 0.5
    # A hexagonal lattice, each drop moved at random within its cell (the gap between drops
    # kept): no rows of drops for the sun's reflections to line up along.
    free = spacing - 2.05 * radius
    drops = []
    row = 0
    y = -0.19
    while y <= 0.19:
        x = -0.37 + (spacing / 2 if row % 2 else 0.0)
        while x <= 0.37:
            drops.append((x + free * jitter(), y + free * jitter(), -1.0 + 4 * radius * jitter()))
            x += spacing
        y += spacing * math.sqrt(3) / 2
        row += 1
    # Octahedra: the tracers fit the exact sphere to them, and radiosity needs no more.
    g.instances("drop", sphere_mesh((0.0, 0.0, 0.0), radius, 4, 2), WATER, drops, SPHERE)
    g.camera((0.0, 0.0, 0.0), math.radians(20.0), rotation=(0.0, 0.0, 0.0, 1.0))
    g.write(os.path.join(here, "water_drop.gltf"), compact_nodes=True)

def analytic(radiance):
    # Node extras: the surface's exact mean radiance, for `radlab bench` to measure error against.
    return {"radlab": {"analytic_radiance": [radiance] * 3}}


def parallel_plates(here):
    # Unit squares one unit apart, facing each other: F = 0.1998243 (Howell C-11, X = Y = 1),
    # so the receiver's exitance is 0.5 * pi * F (the emitter's radiance is 1) and its mean
    # radiance 0.5 * F: the emitter is black, so there is one bounce and no more.
    g = Gltf()
    g.surface("receiver", flat_mesh([[(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (1.0, 1.0, 0.0), (0.0, 1.0, 0.0)]]),
              HALF_GREY, extras=analytic(0.5 * 0.1998243))
    g.surface("emitter", flat_mesh([[(0.0, 0.0, 1.0), (0.0, 1.0, 1.0), (1.0, 1.0, 1.0), (1.0, 0.0, 1.0)]]),
              BLACK_EMITTER, extras=analytic(1.0))
    g.camera((0.5, -1.5, 0.5), 1.0, rotation=(math.sqrt(0.5), 0.0, 0.0, math.sqrt(0.5)))
    g.write(os.path.join(here, "parallel_plates.gltf"))

    # Perpendicular unit squares sharing an edge: F = 0.2000438 (Howell C-14, H = W = 1).
    g = Gltf()
    g.surface("receiver", flat_mesh([[(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (1.0, 1.0, 0.0), (0.0, 1.0, 0.0)]]),
              HALF_GREY, extras=analytic(0.5 * 0.2000438))
    g.surface("emitter", flat_mesh([[(0.0, 0.0, 0.0), (0.0, 0.0, 1.0), (1.0, 0.0, 1.0), (1.0, 0.0, 0.0)]]),
              BLACK_EMITTER, extras=analytic(1.0))
    g.camera((0.5, 2.5, 2.5), 1.0, rotation=(-0.3826834, 0.0, 0.0, 0.9238795))
    g.write(os.path.join(here, "perpendicular_plates.gltf"))


if __name__ == "__main__":
    main()
