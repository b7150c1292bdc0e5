#!/usr/bin/env python3
"""Writes the OBJ + MTL part of radlab's bad-input corpus: small hostile or messy Wavefront
files, one case each (the glTF part is make_corpus.py's, the compressed glTF part
make_compressed_corpus.cpp's).

Deterministic, so running it again rewrites the same bytes; the files are checked in beside it
and `expected.tsv` says what radlab must do with each. Run from anywhere:
`python3 tests/corpus/make_obj_corpus.py`.
"""

import os

HERE = os.path.dirname(os.path.abspath(__file__))

SQUARE = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
LIGHT = "v 0 0 1\nv 0 1 1\nv 1 1 1\nv 1 0 1\n"
MTL = "newmtl floor\nKd 0.5 0.5 0.5\nnewmtl light\nKd 0 0 0\nKe 1 1 1\n"

CASES = {}


def case(name, text):
    CASES[name] = text if isinstance(text, bytes) else text.encode()


def lit(body, mtllib="obj_lit.mtl"):
    """A lit scene (the glTF corpus's lit square: a floor under an emitting square) plus body."""
    return ("mtllib %s\n" % mtllib + SQUARE + LIGHT + "g floor\nusemtl floor\nf 1 2 3 4\n"
            "g light\nusemtl light\nf 5 6 7 8\n" + body)


def build():
    case("obj_lit.mtl", MTL)
    case("obj_lit_square.obj", lit(""))

    # Not OBJ at all.
    case("obj_empty.obj", b"")
    case("obj_not_obj.obj", b"\x89PNG\r\n\x1a\n\0\0\0\rIHDR\0\0\0\x10")

    # Indices that point nowhere.
    case("obj_index_past_vertex_count.obj", lit("f 1 2 99\n"))
    case("obj_index_huge.obj", lit("f 1 2 99999999999\n"))
    case("obj_index_relative_too_far.obj", lit("g far\nf -1 -2 -30\n"))
    case("obj_index_zero.obj", lit("f 0 1 2\n"))
    case("obj_index_garbage.obj", lit("f 1/x/ 2// #3\n"))
    case("obj_normal_index_out_of_range.obj", lit("vn 0 0 1\ng slab\nv 0 0 0.5\nv 1 0 0.5\n"
                                                  "v 1 1 0.5\nf -3//7 -2//7 -1//7\n"))

    # Numbers that are not finite, or that would overflow the parser.
    case("obj_position_inf.obj", lit("v 1e39 0 0.5\nf 1 2 -1\n"))
    case("obj_position_nan.obj", lit("v 0e999999999 0 0.5\nf 1 2 -1\n"))
    case("obj_exponent_overflow.obj", lit("v 1e2147483649 0 0\n"))
    case("obj_face_too_many_corners.obj", lit("f" + " 1" * 300 + "\n"))
    # Skin weights, which radlab does not read: tinyobjloader would convert this joint to int.
    case("obj_skin_weight_huge_joint.obj", lit("vw 1 1e38 0.5 3e9 0.5\n"))
    # Lines that a lone carriage return ends, as tinyobjloader's do (the fuzzer's find: this
    # skin weight had passed the checks, which had split lines at "\n" only).
    case("obj_skin_weight_after_carriage_return.obj", lit("g floor\rvw 1 1e38 0.5 3e9 0.5\n"))
    case("obj_face_too_many_corners_after_carriage_return.obj",
         lit("g floor\rf" + " 1" * 300 + "\n"))

    # Material libraries outside the scene's folder, missing or broken.
    case("obj_mtllib_dotdot.obj", lit("", "../secret.mtl"))
    case("obj_mtllib_absolute.obj", lit("", "/etc/passwd"))
    case("obj_mtllib_remote.obj", lit("", "http://example.com/a.mtl"))
    case("obj_mtllib_missing.obj", lit("", "absent.mtl"))
    case("obj_bad.mtl", "newmtl floor\nKd 0.5 0.5 0.5\nnewmtl light\nKe 1e39 0 0\n")
    case("obj_mtl_emission_infinite.obj", lit("", "obj_bad.mtl"))
    case("obj_negative.mtl", "newmtl floor\nKd -1 0.5 2\nnewmtl light\nKe -1 1 1\nNi 0.1\nillum 7\n")
    case("obj_mtl_negative_values.obj", lit("", "obj_negative.mtl"))
    case("obj_exponent.mtl", "newmtl floor\nKd 1e+0002147483649 0 0\n")
    case("obj_mtl_exponent_overflow.obj", lit("", "obj_exponent.mtl"))
    case("obj_unknown_usemtl.obj", lit("g other\nusemtl nope\nv 0 0 0.5\nv 1 0 0.5\n"
                                       "v 1 1 0.5\nf -3 -2 -1\n"))
    # map_Kd textures: one beside the scene (the glTF corpus's PNG), a truncated one, one
    # outside the folder, a missing one; texture coordinates out of range.
    uv = "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
    textured = ("mtllib %s\n" + SQUARE + LIGHT + uv + "g floor\nusemtl floor\n"
                "f 1/1 2/2 3/3 4/4\ng light\nusemtl light\nf 5 6 7 8\n")
    case("obj_textured.mtl", MTL.replace("Kd 0.5 0.5 0.5", "Kd 1 1 1\nmap_Kd texture_external.png"))
    case("obj_textured.obj", textured % "obj_textured.mtl")
    case("obj_texture_truncated.png", open(os.path.join(HERE, "texture_external.png"), "rb").read()[:40])
    case("obj_texture_truncated.mtl", MTL + "map_Kd obj_texture_truncated.png\n")
    case("obj_texture_truncated.obj", textured % "obj_texture_truncated.mtl")
    case("obj_texture_dotdot.mtl", MTL + "map_Kd ../secret.png\n")
    case("obj_texture_dotdot.obj", textured % "obj_texture_dotdot.mtl")
    case("obj_texture_missing.mtl", MTL + "map_Kd absent.png\n")
    case("obj_texture_missing.obj", textured % "obj_texture_missing.mtl")
    case("obj_texcoord_out_of_range.obj", (textured % "obj_textured.mtl") + "f 1/9 2/2 3/3\n")

    case("obj_optics.mtl", MTL + "newmtl glass\nKs 1 1 1\nNi 1.5\nillum 7\n"
         "newmtl mirror\nKs 0.9 0.9 0.9\nillum 3\n")
    case("obj_glass_and_mirror.obj", lit("v 0.2 0.2 0.3\nv 0.8 0.2 0.3\nv 0.8 0.8 0.3\n"
                                         "v 0.2 0.8 0.3\ng glass\nusemtl glass\nf -4 -3 -2 -1\n"
                                         "v 0.2 0.2 0.6\nv 0.8 0.2 0.6\nv 0.8 0.8 0.6\n"
                                         "g mirror\nusemtl mirror\nf -1 -2 -3\n", "obj_optics.mtl"))

    # Messy geometry that must load and solve: a face repeated from another corner, one wound
    # against its neighbours, a bent quad, a light 1 cm under its ceiling, lines and points.
    case("obj_messy.obj", lit(
        "g box\nv 0 0 0.5\nv 0.5 0 0.5\nv 0.5 0.5 0.5\nv 0 0.5 0.5\nv 0 0 0.9\nv 0.5 0 0.9\n"
        "v 0.5 0.5 0.9\nv 0 0.5 0.9\n"
        "f 9 12 11 10\nf 13 14 15 16\nf 9 10 14 13\nf 10 11 15 14\nf 11 12 16 15\n"
        "f 9 12 16 13\n"  # wound the other way round from its neighbours
        "f 14 15 16 13\n"  # the top again, from another corner
        "g bent\nv 0.6 0.6 0.1\nv 0.9 0.6 0.1\nv 0.9 0.9 0.25\nv 0.6 0.9 0.1\nf -4 -3 -2 -1\n"
        "g lamp\nusemtl light\nv 0.4 0.4 0.99\nv 0.4 0.6 0.99\nv 0.6 0.6 0.99\nv 0.6 0.4 0.99\n"
        "f -4 -3 -2 -1\nl 1 2\np 3\n"))
    case("obj_degenerate.obj", lit("g sliver\nv 0 0 0.5\nv 1 0 0.5\nv 2 0 0.5\nf -3 -2 -1\n"))
    case("obj_only_vertices.obj", SQUARE)
    case("obj_control_chars_in_error.obj", lit("g new\x1b[31mline\nf 1 2 77\n"))


def main():
    build()
    for name, data in sorted(CASES.items()):
        with open(os.path.join(HERE, name), "wb") as f:
            f.write(data)
    print("wrote %d files to %s" % (len(CASES), HERE))


if __name__ == "__main__":
    main()
