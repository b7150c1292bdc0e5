#!/usr/bin/env python3
"""Writes radlab's bad-input corpus: small hostile or odd glTF files, one case each.

Deterministic (fixed seeds, no timestamps), so running it again rewrites the same bytes; the
files are checked in beside it and `expected.tsv` says what radlab must do with each. Run from
anywhere: `python3 tests/corpus/make_corpus.py`. Files listed by hand in expected.tsv that this
script does not write (fuzzer regressions) are left alone.
"""

import base64
import copy
import json
import os
import random
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))

FLOAT, U8, U16, U32 = 5126, 5121, 5123, 5125
SQUARE = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]
SQUARE_INDICES = [0, 1, 2, 0, 2, 3]


def f32(values):
    return b"".join(struct.pack("<3f", *v) for v in values)


class Doc:
    """A glTF document with one buffer, grown a buffer view at a time."""

    def __init__(self):
        self.blob = bytearray()
        self.j = {"asset": {"version": "2.0", "generator": "radlab make_corpus.py"},
                  "scene": 0, "scenes": [{"nodes": []}], "nodes": [], "meshes": [],
                  "accessors": [], "bufferViews": [], "buffers": []}

    def view(self, data, stride=0):
        while len(self.blob) % 4:
            self.blob.append(0)
        v = {"buffer": 0, "byteOffset": len(self.blob), "byteLength": len(data)}
        if stride:
            v["byteStride"] = stride
        self.blob += data
        self.j["bufferViews"].append(v)
        return len(self.j["bufferViews"]) - 1

    def accessor(self, view, ctype, count, typ, **extra):
        a = {"bufferView": view, "componentType": ctype, "count": count, "type": typ}
        a.update(extra)
        self.j["accessors"].append(a)
        return len(self.j["accessors"]) - 1

    def positions(self, pts):
        lo = [min(p[i] for p in pts) for i in range(3)]
        hi = [max(p[i] for p in pts) for i in range(3)]
        return self.accessor(self.view(f32(pts)), FLOAT, len(pts), "VEC3", min=lo, max=hi)

    def indices(self, idx, ctype=U16):
        fmt = {U8: "B", U16: "H", U32: "I"}[ctype]
        return self.accessor(self.view(struct.pack("<%d%s" % (len(idx), fmt), *idx)), ctype,
                             len(idx), "SCALAR")

    def material(self, m):
        self.j.setdefault("materials", []).append(m)
        return len(self.j["materials"]) - 1

    def mesh_node(self, primitives, node=None, root=True):
        self.j["meshes"].append({"primitives": primitives})
        n = dict(node or {})
        n["mesh"] = len(self.j["meshes"]) - 1
        return self.node(n, root)

    def node(self, n, root=True):
        self.j["nodes"].append(n)
        i = len(self.j["nodes"]) - 1
        if root:
            self.j["scenes"][0]["nodes"].append(i)
        return i

    def triangles(self, pts, idx, node=None, material=None, mode=None):
        p = {"attributes": {"POSITION": self.positions(pts)}, "indices": self.indices(idx)}
        if material is not None:
            p["material"] = material
        if mode is not None:
            p["mode"] = mode
        return self.mesh_node([p], node)

    def finished(self, uri=None):
        j = copy.deepcopy(self.j)
        if not j["buffers"]:
            j["buffers"] = [{"byteLength": len(self.blob)}]
        if uri is not None and "uri" not in j["buffers"][0]:
            j["buffers"][0]["uri"] = uri
        return j

    def gltf(self):
        uri = "data:application/octet-stream;base64," + base64.b64encode(self.blob).decode()
        return json.dumps(self.finished(uri), indent=1).encode()

    def glb(self):
        return glb_bytes(json.dumps(self.finished()).encode(), bytes(self.blob))


def glb_bytes(json_bytes, bin_bytes):
    json_bytes += b" " * (-len(json_bytes) % 4)
    bin_bytes += b"\0" * (-len(bin_bytes) % 4)
    body = struct.pack("<II", len(json_bytes), 0x4E4F534A) + json_bytes
    if bin_bytes:
        body += struct.pack("<II", len(bin_bytes), 0x004E4942) + bin_bytes
    return struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body


def lit_square(**material):
    """The unit square lit by a second, emitting square above it: a scene that solves."""
    d = Doc()
    # glTF's default metallicFactor is 1, which would leave no diffuse reflectance at all.
    pbr = {"baseColorFactor": [0.5, 0.5, 0.5, 1], "metallicFactor": 0}
    pbr.update(material.pop("pbrMetallicRoughness", {}))
    m = {"name": "floor", "pbrMetallicRoughness": pbr}
    m.update(material)
    d.triangles(SQUARE, SQUARE_INDICES, {"name": "square"}, d.material(m))
    light = d.material({"name": "light", "emissiveFactor": [1, 1, 1]})
    d.triangles([(0, 0, 1), (0, 1, 1), (1, 1, 1), (1, 0, 1)], SQUARE_INDICES, {"name": "light"},
                light)
    return d


def png_bytes(w, h, rows, colour_type=2, bit_depth=8):
    """A PNG of these rows (bytes each, without the filter byte), or of a bare header."""
    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))
    head = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, bit_depth,
                                                                 colour_type, 0, 0, 0))
    if rows is None:
        return head
    raw = b"".join(b"\0" + r for r in rows)
    return head + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")


# A 4 x 4 checkerboard, orange and white.
CHECKER_PNG = png_bytes(4, 4, [b"".join(bytes((240, 120, 40)) if (x + y) % 2 else b"\xff\xff\xff"
                                        for x in range(4)) for y in range(4)])
# JPEG's start of image, a JFIF header cut short: a truncated JPEG.
TRUNCATED_JPEG = bytes([0xFF, 0xD8, 0xFF, 0xE0, 0x00, 0x10]) + b"JFIF\0\1\1\0\0\1\0\1\0\0" + \
    bytes([0xFF, 0xDB, 0x00, 0x43, 0x00]) + bytes(range(1, 20))


def textured_square(image, texture=None, sampler=None, info=None):
    """lit_square with its floor's base colour from texture 0 of `image` (a JSON object)."""
    d = lit_square(pbrMetallicRoughness={"baseColorFactor": [1, 1, 1, 1],
                                         "baseColorTexture": dict({"index": 0}, **(info or {}))})
    uv = d.accessor(d.view(struct.pack("<8f", 0, 1, 1, 1, 1, 0, 0, 0)), FLOAT, 4, "VEC2")
    d.j["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = uv
    d.j["images"] = [image]
    d.j["textures"] = [dict({"source": 0}, **(texture or {}))]
    if sampler is not None:
        d.j["samplers"] = [sampler]
        d.j["textures"][0]["sampler"] = 0
    return d


def png_uri(data, mime="image/png"):
    return "data:%s;base64,%s" % (mime, base64.b64encode(data).decode())


CASES = {}


def case(name, data):
    CASES[name] = data if isinstance(data, bytes) else data.encode()


def build():
    good = lit_square()
    good_json = good.gltf()
    case("ok_lit_square.gltf", good_json)
    case("ok_lit_square.glb", good.glb())

    # Not glTF at all.
    case("empty.gltf", b"")
    case("empty.glb", b"")
    rng = random.Random(8)
    noise = bytearray(rng.getrandbits(8) for _ in range(2048))
    noise[0] = 0xFF  # neither '{' nor the .glb magic
    case("random_bytes.glb", bytes(noise))
    case("random_bytes.gltf", bytes(noise[:512]))
    case("not_gltf.gltf", "This is not a scene.\n")
    case("json_array.gltf", "[1, 2, 3]")
    case("json_string.gltf", '"glTF"')
    case("utf16_bom.gltf", b"\xff\xfe{\0}\0")
    case("truncated_json.gltf", good_json[: len(good_json) // 2])
    case("json_trailing_garbage.gltf", good_json + b"\n}}}")

    d = lit_square()
    del d.j["asset"]
    case("missing_asset.gltf", d.gltf())
    d.j["asset"] = {"generator": "x"}
    case("missing_asset_version.gltf", d.gltf())
    d.j["asset"] = {"version": "1.0"}
    case("gltf_version_1.gltf", d.gltf())
    d.j["asset"] = "2.0"
    case("asset_not_object.gltf", d.gltf())

    # .glb containers that lie.
    glb = good.glb()
    json_len = struct.unpack_from("<I", glb, 12)[0]
    case("glb_truncated_header.glb", glb[:10])
    case("glb_header_only.glb", glb[:12])
    case("glb_truncated_half.glb", glb[: len(glb) // 2])

    def patched(offset, value, data=glb):
        b = bytearray(data)
        struct.pack_into("<I", b, offset, value)
        return bytes(b)

    case("glb_length_longer_than_file.glb", patched(8, len(glb) + 1000))
    case("glb_length_huge.glb", patched(8, 0xFFFFFFFF))
    case("glb_length_too_small.glb", patched(8, 12))
    case("glb_version_1.glb", patched(4, 1))
    case("glb_json_chunk_overruns.glb", patched(12, len(glb)))
    case("glb_json_chunk_huge.glb", patched(12, 0xFFFFFFF0))
    case("glb_json_chunk_short.glb", patched(12, json_len // 2))
    case("glb_json_chunk_zero.glb", patched(12, 0))
    case("glb_first_chunk_not_json.glb", patched(16, 0x004E4942))
    case("glb_bin_chunk_overruns.glb", patched(20 + json_len, 0xFFFFFFF0))
    case("glb_bin_chunk_wrong_type.glb", patched(24 + json_len, 0x12345678))
    d = lit_square()
    d.j["buffers"] = [{"byteLength": len(d.blob) + 64}]
    case("glb_buffer_longer_than_bin.glb", d.glb())
    d.j["buffers"] = [{"byteLength": 1 << 40}]
    case("glb_buffer_byte_length_huge.glb", d.glb())
    case("glb_no_bin_chunk.glb", glb_bytes(json.dumps(lit_square().finished()).encode(), b""))

    # Accessors and buffer views that point past their data.
    def broken(edit, name, as_glb=False):
        d = lit_square()
        edit(d.j)
        case(name, d.glb() if as_glb else d.gltf())

    broken(lambda j: j["accessors"][0].update(count=1000), "accessor_count_overrun.gltf")
    broken(lambda j: j["accessors"][0].update(count=1000), "accessor_count_overrun.glb", True)
    broken(lambda j: j["accessors"][0].update(byteOffset=40), "accessor_offset_overrun.gltf")
    broken(lambda j: j["accessors"][0].update(byteOffset=1 << 62), "accessor_offset_huge.gltf")
    broken(lambda j: j["accessors"][0].update(count=4_000_000_000), "accessor_count_huge.gltf")
    broken(lambda j: j["accessors"][0].update(count=0), "accessor_count_zero.gltf")
    broken(lambda j: j["accessors"][0].update(type="VEC2"), "accessor_wrong_type.gltf")
    broken(lambda j: j["accessors"][0].update(componentType=5130), "accessor_component_double.gltf")
    broken(lambda j: j["accessors"][1].update(componentType=FLOAT), "indices_float.gltf")
    broken(lambda j: j["accessors"][1].update(type="VEC3", count=2), "indices_vec3.gltf")
    broken(lambda j: j["bufferViews"][0].update(byteLength=100000), "buffer_view_overrun.gltf")
    broken(lambda j: j["bufferViews"][0].update(byteOffset=1 << 63), "buffer_view_offset_huge.gltf")
    broken(lambda j: j["bufferViews"][0].update(byteStride=4), "buffer_view_stride_too_small.gltf")
    broken(lambda j: j["bufferViews"][0].update(byteStride=252), "buffer_view_stride_overrun.gltf")
    broken(lambda j: j["bufferViews"][0].update(buffer=3), "buffer_view_buffer_out_of_range.gltf")
    broken(lambda j: j["accessors"][0].update(bufferView=42), "accessor_view_out_of_range.gltf")
    broken(lambda j: j["accessors"][0].pop("bufferView"), "accessor_without_data.gltf")

    # Indices of every kind that point nowhere.
    def prim(j):
        return j["meshes"][0]["primitives"][0]

    broken(lambda j: prim(j)["attributes"].update(POSITION=99), "position_accessor_out_of_range.gltf")
    broken(lambda j: prim(j).update(indices=77), "indices_accessor_out_of_range.gltf")
    broken(lambda j: prim(j).update(material=5), "material_out_of_range.gltf")
    broken(lambda j: j["nodes"][0].update(mesh=9), "mesh_out_of_range.gltf")
    broken(lambda j: j["nodes"][0].update(mesh=-7), "mesh_negative.gltf")
    broken(lambda j: j["scenes"][0]["nodes"].append(50), "scene_node_out_of_range.gltf")
    broken(lambda j: j["nodes"][0].update(children=[12]), "child_out_of_range.gltf")
    broken(lambda j: j["nodes"][0].update(children=[-3]), "child_negative.gltf")
    broken(lambda j: j.update(scene=4), "default_scene_out_of_range.gltf")
    broken(lambda j: j["nodes"][0].update(camera=2), "camera_out_of_range.gltf")
    broken(lambda j: j["nodes"][0].update(extensions={"KHR_lights_punctual": {"light": 3}}),
           "light_out_of_range.gltf")
    broken(lambda j: j["nodes"][0].update(extensions={"KHR_lights_punctual": {"light": 1e300}}),
           "light_index_huge.gltf")
    broken(lambda j: prim(j)["attributes"].pop("POSITION"), "no_position.gltf")
    broken(lambda j: j.update(bufferViews=[]), "no_buffer_views.gltf")

    d = Doc()
    d.triangles(SQUARE, [0, 1, 2, 0, 2, 9])
    case("index_past_vertex_count.gltf", d.gltf())
    d = Doc()
    d.triangles(SQUARE, [0, 1, 2, 0, 2, 0xFFFF])
    case("index_0xffff.gltf", d.gltf())
    for name, bad in (("nan", float("nan")), ("inf", float("inf")), ("neg_inf", float("-inf"))):
        d = Doc()
        d.triangles([(0, 0, 0), (1, 0, 0), (1, bad, 0), (0, 1, 0)], SQUARE_INDICES)
        d.j["accessors"][0].pop("min")
        d.j["accessors"][0].pop("max")
        case("position_%s.gltf" % name, d.gltf())
    d = lit_square()
    n = d.accessor(d.view(f32([(0, 0, 1)] * 3)), FLOAT, 3, "VEC3")
    d.j["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = n
    case("normal_count_mismatch.gltf", d.gltf())
    d = lit_square()
    n = d.accessor(d.view(f32([(0, 0, 0)] * 4)), FLOAT, 4, "VEC3")
    d.j["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = n
    case("normals_zero.gltf", d.gltf())

    # URIs that would read outside the scene's folder, or that are broken.
    def with_uri(uri, name, key="buffers"):
        d = lit_square()
        j = d.finished("data:application/octet-stream;base64," +
                       base64.b64encode(d.blob).decode())
        if key == "buffers":
            j["buffers"][0]["uri"] = uri
        else:
            j["images"] = [{"uri": uri}]
        case(name, json.dumps(j, indent=1))

    with_uri("/etc/passwd", "uri_absolute.gltf")
    with_uri("file:///etc/passwd", "uri_file_scheme.gltf")
    with_uri("C:/Windows/win.ini", "uri_windows_drive.gltf")
    with_uri("\\\\server\\share\\x.bin", "uri_unc.gltf")
    with_uri("../secret.bin", "uri_dotdot.gltf")
    with_uri("sub/../../secret.bin", "uri_dotdot_nested.gltf")
    with_uri("%2e%2e/secret.bin", "uri_dotdot_percent.gltf")
    with_uri("http://example.com/scene.bin", "uri_remote_http.gltf")
    with_uri("//example.com/scene.bin", "uri_remote_protocol_relative.gltf")
    with_uri("", "uri_empty.gltf")
    with_uri("absent.bin", "uri_missing_file.gltf")
    with_uri("../secret.png", "image_uri_dotdot.gltf", "images")
    with_uri("https://example.com/t.png", "image_uri_remote.gltf", "images")
    # Textures: good ones (embedded, beside the scene, in a buffer view, grey with alpha), and
    # images that lie about their size, stop short, have no valid channel layout, or are not
    # PNG or JPEG; indices that point nowhere.
    case("texture_ok.gltf", textured_square({"uri": png_uri(CHECKER_PNG)},
                                            sampler={"wrapS": 33071, "magFilter": 9728},
                                            info={"extensions": {"KHR_texture_transform": {
                                                "offset": [0.5, 0], "rotation": 0.3}}}).gltf())
    case("texture_external.gltf", textured_square({"uri": "texture_external.png"}).gltf())
    case("texture_external.png", CHECKER_PNG)
    d = textured_square({})
    d.j["images"][0] = {"bufferView": d.view(CHECKER_PNG), "mimeType": "image/png"}
    case("texture_buffer_view.glb", d.glb())
    d.j["bufferViews"][-1]["byteLength"] = 1 << 20
    case("texture_buffer_view_overrun.glb", d.glb())
    grey_alpha = png_bytes(2, 2, [b"\x80\xff\x40\xff", b"\x20\xff\xc0\xff"], colour_type=4)
    case("texture_grey_alpha.gltf", textured_square({"uri": png_uri(grey_alpha)}).gltf())
    case("texture_huge_dimensions.gltf",
         textured_square({"uri": png_uri(png_bytes(20000, 10000, None))}).gltf())
    case("texture_too_many_pixels.gltf",
         textured_square({"uri": png_uri(png_bytes(9000, 9000, None))}).gltf())
    case("texture_truncated_png.gltf",
         textured_square({"uri": png_uri(CHECKER_PNG[:len(CHECKER_PNG) * 2 // 3])}).gltf())
    case("texture_truncated_jpeg.gltf",
         textured_square({"uri": png_uri(TRUNCATED_JPEG, "image/jpeg")}).gltf())
    case("texture_bad_channels.gltf",
         textured_square({"uri": png_uri(png_bytes(2, 2, [b"\0" * 4] * 2, colour_type=5))}).gltf())
    case("texture_not_png_or_jpeg.gltf",
         textured_square({"uri": png_uri(b"GIF89a\x01\x00\x01\x00", "image/gif")}).gltf())
    case("texture_missing_file.gltf", textured_square({"uri": "absent.png"}).gltf())
    case("texture_source_out_of_range.gltf",
         textured_square({"uri": png_uri(CHECKER_PNG)}, texture={"source": 9}).gltf())
    d = textured_square({"uri": png_uri(CHECKER_PNG)})
    d.j["textures"][0]["sampler"] = 4
    case("texture_sampler_out_of_range.gltf", d.gltf())
    case("texture_index_out_of_range.gltf",
         textured_square({"uri": png_uri(CHECKER_PNG)}, info={"index": 5}).gltf())
    case("texture_transform_huge.gltf",
         textured_square({"uri": png_uri(CHECKER_PNG)}, info={"extensions": {
             "KHR_texture_transform": {"scale": [1e300, 1]}}}).gltf())

    with_uri("data:application/octet-stream;base64,!!!!not-base64$$$", "data_uri_bad_base64.gltf")
    with_uri("data:application/octet-stream;base64,AAAA", "data_uri_too_short.gltf")
    with_uri("data:text/plain,hello", "data_uri_not_base64.gltf")

    # A declared byteLength far beyond the data: external, embedded, .glb (above).
    d = lit_square()
    j = d.finished("huge_byte_length.bin")
    j["buffers"][0]["byteLength"] = 1 << 40
    case("huge_byte_length.gltf", json.dumps(j, indent=1))
    case("huge_byte_length.bin", bytes(d.blob))
    j = d.finished("data:application/octet-stream;base64," + base64.b64encode(d.blob).decode())
    j["buffers"][0]["byteLength"] = 1 << 40
    case("huge_byte_length_embedded.gltf", json.dumps(j, indent=1))
    d = lit_square()
    j = d.finished("external_ok.bin")
    case("external_ok.gltf", json.dumps(j, indent=1))
    case("external_ok.bin", bytes(d.blob))

    # Extensions.
    broken(lambda j: j.update(extensionsRequired=["KHR_materials_pbrSpecularGlossiness"],
                              extensionsUsed=["KHR_materials_pbrSpecularGlossiness"]),
           "required_extension_unsupported.gltf")
    broken(lambda j: j.update(extensionsRequired=[7]), "required_extension_not_a_string.gltf")
    broken(lambda j: j.update(extensionsUsed=["EXT_unknown_optional"]), "used_extension_unknown.gltf")

    # Materials that are odd but loadable, and some that are not.
    case("reflectance_over_one.gltf",
         lit_square(pbrMetallicRoughness={"baseColorFactor": [1.5, 2, 1, 1]}).gltf())
    case("negative_emission.gltf", lit_square(emissiveFactor=[-1, 0.5, 0]).gltf())
    case("negative_base_color.gltf",
         lit_square(pbrMetallicRoughness={"baseColorFactor": [-0.5, 0.5, 0.5, 1]}).gltf())
    case("metallic_out_of_range.gltf",
         lit_square(pbrMetallicRoughness={"metallicFactor": 3}).gltf())
    case("emissive_strength_huge.gltf",
         lit_square(emissiveFactor=[1, 1, 1],
                    extensions={"KHR_materials_emissive_strength": {"emissiveStrength": 1e39}}
                    ).gltf())
    case("base_color_overflow.gltf",
         lit_square(pbrMetallicRoughness={"baseColorFactor": [1e39, 0.5, 0.5, 1]}).gltf())
    case("ior_below_one.gltf",
         lit_square(extensions={"KHR_materials_ior": {"ior": 0.5}}).gltf())
    # KHR_materials_diffuse_transmission: ρ + τ over 1 is scaled down; a colour that is no
    # colour is refused.
    case("diffuse_transmission_over_one.gltf",
         lit_square(pbrMetallicRoughness={"baseColorFactor": [1, 1, 1, 1], "metallicFactor": 0},
                    extensions={"KHR_materials_diffuse_transmission": {
                        "diffuseTransmissionFactor": 0.5,
                        "diffuseTransmissionColorFactor": [1, 1, 1]}}).gltf())
    case("diffuse_transmission_colour_not_array.gltf",
         lit_square(extensions={"KHR_materials_diffuse_transmission": {
             "diffuseTransmissionFactor": 0.5, "diffuseTransmissionColorFactor": "white"}}).gltf())
    case("dispersion_negative.gltf",
         lit_square(extensions={"KHR_materials_dispersion": {"dispersion": -1}}).gltf())

    # Geometry: degenerate, zero scale, not triangles.
    d = lit_square()
    d.triangles([(0, 0, 0.5), (1, 0, 0.5), (2, 0, 0.5), (0, 1, 0.5)], [0, 1, 2, 0, 1, 3],
                {"name": "half_degenerate"})
    case("degenerate_triangles.gltf", d.gltf())
    d = lit_square()
    d.triangles([(0, 0, 0.5)] * 3, [0, 1, 2], {"name": "point"})
    case("all_degenerate.gltf", d.gltf())
    d = lit_square()
    d.triangles(SQUARE, SQUARE_INDICES, {"name": "flat", "scale": [0, 0, 0]})
    case("zero_scale_node.gltf", d.gltf())
    d = lit_square()
    d.triangles(SQUARE, SQUARE_INDICES, {"name": "squashed", "scale": [1, 1e-30, 1],
                                         "rotation": [0.7071068, 0, 0, 0.7071068]})
    case("nearly_zero_scale_node.gltf", d.gltf())
    d = lit_square()
    d.triangles(SQUARE, SQUARE_INDICES, {"name": "mirrored", "scale": [-1, 1, 1],
                                         "translation": [1, 0, 0.5]})
    case("mirrored_node.gltf", d.gltf())
    for mode, label in ((0, "points"), (1, "lines"), (2, "line_loop"), (3, "line_strip"),
                        (9, "invalid")):
        d = lit_square()
        d.triangles(SQUARE, SQUARE_INDICES, {"name": label}, mode=mode)
        case("mode_%s.gltf" % label, d.gltf())
    d = lit_square()
    d.triangles(SQUARE, [0, 1, 3, 2], {"name": "strip", "translation": [0, 0, 0.5]}, mode=5)
    d.triangles(SQUARE, [0, 1, 2, 3], {"name": "fan", "translation": [0, 0, 0.25]}, mode=6)
    case("strip_and_fan.gltf", d.gltf())
    d = lit_square()
    d.triangles(SQUARE, [0, 1, 2, 0, 2], {"name": "trailing", "translation": [0, 0, 0.5]})
    case("trailing_indices.gltf", d.gltf())
    d = Doc()
    d.triangles([(0, 0, 0), (1e30, 0, 0), (0, 1e30, 0)], [0, 1, 2])
    case("huge_coordinates.gltf", d.gltf())
    broken(lambda j: j["nodes"][0].update(scale=[1e38, 1e38, 1e38], translation=[0, 0, 1e38]),
           "world_position_overflow.gltf")
    broken(lambda j: j["nodes"][0].update(rotation=[0, 0, 0, 0]), "rotation_zero.gltf")
    broken(lambda j: j["nodes"][0].update(matrix=[1e39] + [0] * 15), "matrix_overflow.gltf")
    broken(lambda j: j["nodes"][0].update(matrix=[0] * 16), "matrix_zero.gltf")
    broken(lambda j: j["nodes"][0].update(matrix=[1, 0, 0]), "matrix_short.gltf")

    # Sparse accessors: supported, so the valid one loads and the broken ones are refused.
    def sparse_square(count=1, index=2, values=None, index_type=U8):
        d = lit_square()
        fmt = {U8: "B", U16: "H", U32: "I"}[index_type]
        iv = d.view(struct.pack("<%d%s" % (count, fmt), *([index] * count)))
        vv = d.view(f32(values or [(1, 1.5, 0)] * count))
        d.j["accessors"][0]["sparse"] = {"count": count,
                                         "indices": {"bufferView": iv, "componentType": index_type},
                                         "values": {"bufferView": vv}}
        return d

    case("sparse_ok.gltf", sparse_square().gltf())
    case("sparse_index_past_count.gltf", sparse_square(index=40).gltf())
    d = sparse_square()
    d.j["accessors"][0]["sparse"]["count"] = 3
    case("sparse_count_over_values.gltf", d.gltf())
    d = sparse_square()
    d.j["accessors"][0]["sparse"]["count"] = 1000
    case("sparse_count_over_accessor.gltf", d.gltf())
    d = sparse_square()
    d.j["accessors"][0]["sparse"]["indices"]["componentType"] = FLOAT
    case("sparse_indices_float.gltf", d.gltf())
    d = sparse_square()
    d.j["accessors"][0]["sparse"]["values"]["bufferView"] = 30
    case("sparse_values_view_out_of_range.gltf", d.gltf())
    d = sparse_square(values=[(float("nan"), 0, 0)])
    case("sparse_value_nan.gltf", d.gltf())

    # Node hierarchies: cycles, two parents, deep chains.
    broken(lambda j: (j["nodes"][0].update(children=[1]), j["nodes"][1].update(children=[0])),
           "node_cycle.gltf")
    broken(lambda j: j["nodes"][0].update(children=[0]), "node_self_child.gltf")
    broken(lambda j: (j["nodes"].append({"children": [0]}), j["nodes"].append({"children": [0]}),
                      j["scenes"][0]["nodes"].extend([2, 3])), "node_two_parents.gltf")
    broken(lambda j: (j.pop("scenes"), j.pop("scene"), j["nodes"][0].update(children=[1]),
                      j["nodes"][1].update(children=[0])), "node_cycle_without_scenes.gltf")
    broken(lambda j: j["scenes"][0]["nodes"].extend([0, 0]), "scene_lists_node_twice.gltf")
    d = lit_square()
    first = len(d.j["nodes"])
    depth = 5000
    for i in range(depth):
        d.j["nodes"].append({"children": [first + i + 1]} if i + 1 < depth else {"mesh": 0})
    d.j["scenes"][0]["nodes"].append(first)
    case("deep_node_chain.gltf", d.gltf())
    # Deeply nested JSON (in extras, which tinygltf converts recursively), spliced in as text:
    # Python's own json module cannot nest that deep.
    for depth, name in ((200, "deep_json_nesting.gltf"), (100000, "very_deep_json_nesting.gltf")):
        text = lit_square().gltf().decode()
        nest = "[" * depth + "]" * depth
        case(name, text.replace('"scene": 0', '"extras": %s, "scene": 0' % nest, 1))

    # Scenes that load but cannot light anything, and other oddities.
    d = Doc()
    case("no_nodes.gltf", json.dumps({"asset": {"version": "2.0"}}))
    d = Doc()
    d.triangles(SQUARE, SQUARE_INDICES, {"name": "dark"})
    case("no_emitter.gltf", d.gltf())
    broken(lambda j: (j.update(cameras=[{"type": "orthographic",
                                         "orthographic": {"xmag": 1, "ymag": 1, "znear": 0.1,
                                                          "zfar": 10}}]),
                      j["nodes"].append({"camera": 0, "translation": [0.5, 0.5, 3]}),
                      j["scenes"][0]["nodes"].append(2)), "camera_orthographic.gltf")
    broken(lambda j: (j.update(cameras=[{"type": "perspective",
                                         "perspective": {"yfov": -4, "znear": 0.1}}]),
                      j["nodes"].append({"camera": 0, "translation": [0.5, 0.5, 3]}),
                      j["scenes"][0]["nodes"].append(2)), "camera_bad_yfov.gltf")

    def with_light(light, name):
        def edit(j):
            j["extensionsUsed"] = ["KHR_lights_punctual"]
            j["extensions"] = {"KHR_lights_punctual": {"lights": [light]}}
            j["nodes"].append({"translation": [0.5, 0.5, 0.5],
                               "extensions": {"KHR_lights_punctual": {"light": 0}}})
            j["scenes"][0]["nodes"].append(2)
        broken(edit, name)

    with_light({"type": "point", "intensity": -5}, "light_negative_intensity.gltf")
    with_light({"type": "area", "intensity": 1}, "light_unknown_type.gltf")
    with_light({"type": "spot", "intensity": 1, "spot": {"innerConeAngle": 2,
                                                         "outerConeAngle": 0.1}},
               "light_spot_cones_swapped.gltf")
    # CSG solids (extras.radlab.csg on a node without a mesh) with malformed trees.
    def with_csg(tree, name):
        def edit(j):
            j["nodes"].append({"name": "solid", "extras": {"radlab": {"material": 0, "csg": tree}}})
            j["scenes"][0]["nodes"].append(len(j["nodes"]) - 1)
        broken(edit, name)

    ball = {"sphere": {"center": [0.5, 0.5, 0.5], "radius": 0.2}}
    with_csg({"torus": {"radius": 1}}, "csg_unknown_primitive.gltf")
    with_csg({"difference": [ball, {"mesh": {"node": 0}}]}, "csg_mesh_not_closed.gltf")
    with_csg({"cylinder": {"base": [0, 0, 0], "axis": [0, 0, 0], "height": 1, "radius": 1}},
             "csg_cylinder_zero_axis.gltf")
    deep = ball
    for _ in range(100):  # past the CSG limit of 64, within the JSON limit of 256 levels
        deep = {"union": [deep]}
    with_csg(deep, "csg_nested_too_deep.gltf")
    broken(lambda j: [j["meshes"][0]["primitives"].append(j["meshes"][0]["primitives"][0])
                      for _ in range(200)], "many_primitives.gltf")
    broken(lambda j: j["nodes"][0].update(name="x" * 5000), "long_node_name.gltf")
    broken(lambda j: j["nodes"][0].update(name="new\nline\x1b[31m"), "control_chars_in_name.gltf")
    # A message quoting a name from the file must still be one line, and no terminal escape.
    broken(lambda j: j["nodes"][0].update(name="new\nline\x1b[31m", mesh=9),
           "control_chars_in_error.gltf")


def main():
    build()
    for name, data in sorted(CASES.items()):
        with open(os.path.join(HERE, name), "wb") as f:
            f.write(data)
    print("wrote %d files to %s" % (len(CASES), HERE))


if __name__ == "__main__":
    main()
