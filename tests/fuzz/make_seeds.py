#!/usr/bin/env python3
"""Writes the checked-in seed corpora of the fuzz targets (run from anywhere; deterministic).

  tests/fuzz/corpus/builder_numerics/  paths of every kind, valid and hostile (NaN, inf, 1e300, ...)
  tests/fuzz/corpus/arc_length/        valid paths with cusps, repeated points, closed loops
  tests/fuzz/corpus/export_roundtrip/  paths plus rail and export settings (timing, wrap, axes)
  tests/fuzz/corpus/gltf_import/       the sample files of tests/data/gltf (external buffers
                                       embedded as data: URIs, since the target has no file
                                       system) and bad variants of them (truncated, wrong counts,
                                       bad indices, non-finite values, bad GLB headers); sparse
                                       accessors, valid and one bad variant per rule

The numeric encodings mirror fuzz_support.hpp (Bytes, decode_path): a header byte (kind = byte % 6,
0x08 closed, 0x10 clamp ends, 0x20 2D), a layout byte (0x01 hermite tangents, 0x02 in/out tangents,
0x04 times, 0x08 alpha, 0x10 tension, 0x40/0x80 one time too few/many), a count byte (% 22), then
numbers: a hostile number is a selector byte (see Bytes::wild) and its payload, a moderate number
is a little-endian int16 / 256.
"""
import base64
import json
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
CORPUS = os.path.join(HERE, "corpus")

KINDS = {"catmull-rom": 0, "hermite": 1, "bezier": 2, "bspline": 3, "linear": 4, "step": 5}


def moderate(x):
    return struct.pack("<h", max(-32768, min(32767, int(round(x * 256)))))


def wild(x):
    """Encodes a number for Bytes::wild: special values by selector, others as moderate (10)."""
    if isinstance(x, str):
        return {"nan": b"\x00", "inf": b"\x01", "-inf": b"\x02", "denorm": b"\x03\x05", "1e300": b"\x04",
                "-1e300": b"\x05", "max": b"\x06", "-0": b"\x07", "1e-300": b"\x09"}[x]
    if abs(x) >= 128:
        return b"\x08" + struct.pack("<d", x)
    return b"\x0a" + moderate(x)


def _path_bytes(kind, points, closed=False, hostile=False, times=None, tangents=None, inout=None, alpha=None,
               tension=None, clamp=False, two_d=False):
    head = KINDS[kind] | (0x08 if closed else 0) | (0x10 if clamp else 0) | (0x20 if two_d else 0)
    layout = (0x01 if tangents else 0) | (0x02 if inout else 0) | (0x04 if times is not None else 0) | \
             (0x08 if alpha is not None else 0) | (0x10 if tension is not None else 0)
    num = wild if hostile else moderate
    out = bytes([head, layout, len(points)])
    dims = 2 if two_d else 3
    for p in points:
        for c in p[:dims]:
            out += num(c)
    for group in ([tangents] if tangents else []) + (list(inout) if inout else []):
        for p in group:
            for c in p[:dims]:
                out += num(c)
    if times is not None:
        out += num(times[0])
        for a, b in zip(times, times[1:]):
            if isinstance(a, str) or isinstance(b, str):
                out += b"\xff" + wild(b)  # a step byte >= 250 reads a wild step (hostile only)
            else:
                out += bytes([max(0, min(249, int(round((b - a) * 16)) - 1))])
    if alpha is not None:
        out += num(alpha) if hostile else bytes([int(alpha * 4)])
    if tension is not None:
        out += num(tension) if hostile else moderate(tension * 64)
    return out


SQUARE = [(0, 0, 0), (4, 0, 0), (4, 4, 1), (0, 4, 0)]
WAVE = [(i, (-1) ** i * 2.5, i * 0.25) for i in range(8)]
BEZIER = [(0, 0, 0), (1, 3, 0), (3, 3, 1), (4, 0, 0), (5, -3, 0), (7, -3, 2), (8, 0, 0)]
CUSP = [(0, 0, 0), (2, 2, 0), (0, 2, 0), (2, 0, 0)]
REPEAT = [(0, 0, 0), (1, 0, 0), (1, 0, 0), (2, 1, 0), (3, 1, 0)]


def numeric_paths(hostile=False):
    """Valid paths of every kind; `hostile` encodes them for a target that reads wild numbers."""
    def path_bytes(*args, **kwargs):
        return _path_bytes(*args, hostile=hostile, **kwargs)
    seeds = {
        "catmull_rom_centripetal": path_bytes("catmull-rom", WAVE),
        "catmull_rom_uniform_closed": path_bytes("catmull-rom", SQUARE, closed=True, alpha=0.0),
        "catmull_rom_times": path_bytes("catmull-rom", WAVE, times=[0.5 * i for i in range(8)]),
        "catmull_rom_clamp_tension": path_bytes("catmull-rom", SQUARE, clamp=True, tension=0.9),
        "hermite_tangents": path_bytes("hermite", SQUARE, tangents=[(1, 0, 0), (0, 1, 0), (-1, 0, 0), (0, -1, 0)]),
        "hermite_inout_times": path_bytes("hermite", SQUARE, inout=([(0, 0, 0)] * 4, [(3, 3, 0)] * 4),
                                          times=[0, 1, 2.5, 3]),
        "hermite_implicit": path_bytes("hermite", WAVE),
        "bezier_open": path_bytes("bezier", BEZIER),
        "bezier_closed": path_bytes("bezier", BEZIER[:6], closed=True),
        "bezier_cusp": path_bytes("bezier", CUSP),
        "bspline_open": path_bytes("bspline", WAVE),
        "bspline_closed_2d": path_bytes("bspline", SQUARE, closed=True, two_d=True),
        "linear_repeat": path_bytes("linear", REPEAT),
        "linear_times": path_bytes("linear", SQUARE, times=[0, 1, 1.5, 4]),
        "step_one_key": path_bytes("step", [(1, 2, 3)]),
        "step_keys": path_bytes("step", SQUARE, times=[0, 1, 2, 3]),
    }
    return seeds


def hostile_paths():
    def path_bytes(*args, **kwargs):
        return _path_bytes(*args, **kwargs)
    return {
        "bezier_nan": path_bytes("bezier", [(0, 0, 0), ("nan", 1, 0), (2, 2, 0), (3, 0, 0)], hostile=True),
        "bezier_1e300": path_bytes("bezier", [(0, 0, 0), ("1e300", 1, 0), (2, "-1e300", 0), (3, 0, 0)], hostile=True),
        "bezier_max": path_bytes("bezier", [("max", 0, 0), ("-1e300", 1, 0), (2, 2, 0), ("max", 0, 0)], hostile=True),
        "bspline_denormal": path_bytes("bspline", [("denorm", 0, 0), (0, "denorm", 0), ("1e-300", 0, "denorm")],
                                       hostile=True),
        "catmull_rom_inf": path_bytes("catmull-rom", [(0, 0, 0), ("inf", 0, 0), (1, 1, 1)], hostile=True),
        "catmull_rom_huge_closed": path_bytes("catmull-rom", [("1e300", 0, 0), (0, "1e300", 0), ("-1e300", 0, 0)],
                                              closed=True, hostile=True),
        "catmull_rom_bad_alpha": path_bytes("catmull-rom", WAVE[:4], alpha="nan", hostile=True),
        "hermite_huge_tangents": path_bytes("hermite", SQUARE, tangents=[("1e300", 0, 0)] * 4, hostile=True),
        "linear_negative_zero": path_bytes("linear", [("-0", "-0", "-0"), (1, 1, 1)], hostile=True),
        "step_huge_times": path_bytes("step", [(0, 0, 0), (1, 1, 1)], times=["1e300", "1e300"], hostile=True),
    }


def rail_suffix(timing, wrap=0, tangent=False, camera=False, binary=True, zup=False, scale=0, fps=26):
    """The bytes fuzz_export_roundtrip reads after the path: mode, start, speed, duration, [yfov],
    export flags, fps."""
    mode = timing | (wrap << 3) | (0x20 if tangent else 0) | (0x40 if camera else 0)
    out = bytes([mode, 2, 16, 8])
    if camera:
        out += bytes([30])
    flags = (1 if binary else 0) | (2 if zup else 0) | (4 if scale == 1 else 8 if scale == 2 else 0)
    return out + bytes([flags, fps])


def roundtrip_seeds():
    paths = numeric_paths()
    return {
        "keys_catmull_rom_times": paths["catmull_rom_times"] + rail_suffix(0),
        "keys_bezier_camera_gltf": paths["bezier_open"] + rail_suffix(0, camera=True, binary=False),
        "keys_step": paths["step_keys"] + rail_suffix(0),
        "keys_linear_zup": paths["linear_times"] + rail_suffix(0, zup=True, scale=1),
        "speed_loop_tangent": paths["bspline_open"] + rail_suffix(1, wrap=1, tangent=True),
        "speed_hermite_scale100": paths["hermite_tangents"] + rail_suffix(1, scale=2),
        "duration_pingpong": paths["catmull_rom_uniform_closed"] + rail_suffix(2 | 4, wrap=2, zup=True),
        "duration_cusp": paths["bezier_cusp"] + rail_suffix(2, camera=True),
    }


# --- glTF seeds -----------------------------------------------------------------------------------

def glb_split(data):
    assert data[:4] == b"glTF"
    json_len = struct.unpack_from("<I", data, 12)[0]
    text = json.loads(data[20:20 + json_len])
    rest = data[20 + json_len:]
    bin_chunk = rest[8:8 + struct.unpack_from("<I", rest, 0)[0]] if len(rest) >= 8 else b""
    return text, bin_chunk


def glb_join(doc, bin_chunk):
    text = json.dumps(doc, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    bin_chunk += b"\0" * (-len(bin_chunk) % 4)
    total = 12 + 8 + len(text) + (8 + len(bin_chunk) if bin_chunk else 0)
    out = struct.pack("<III", 0x46546C67, 2, total) + struct.pack("<II", len(text), 0x4E4F534A) + text
    if bin_chunk:
        out += struct.pack("<II", len(bin_chunk), 0x004E4942) + bin_chunk
    return out


def embed(gltf_path):
    doc = json.load(open(gltf_path))
    folder = os.path.dirname(gltf_path)
    for buf in doc.get("buffers", []):
        uri = buf.get("uri", "")
        if uri and not uri.startswith("data:"):
            raw = open(os.path.join(folder, uri), "rb").read()
            buf["uri"] = "data:application/octet-stream;base64," + base64.b64encode(raw).decode()
    doc.pop("images", None)  # images are never decoded; an external one would be refused
    for tex in doc.get("textures", []):
        tex.pop("source", None)
    return doc


def gltf_seeds():
    seeds = {}
    data_dir = os.path.join(ROOT, "tests", "data", "gltf")
    embedded_docs = {}
    for model in sorted(os.listdir(data_dir)):
        folder = os.path.join(data_dir, model)
        if not os.path.isdir(folder):
            continue
        for variant in sorted(os.listdir(folder)):
            vdir = os.path.join(folder, variant)
            if not os.path.isdir(vdir):
                continue
            for name in sorted(os.listdir(vdir)):
                full = os.path.join(vdir, name)
                if name.endswith(".glb"):
                    seeds[model + "_" + variant + ".glb"] = open(full, "rb").read()
                elif name.endswith(".gltf"):
                    doc = embed(full)
                    embedded_docs[model] = doc
                    seeds[model + "_" + variant + ".gltf"] = (json.dumps(doc, indent=1) + "\n").encode()

    # Bad variants (one rule each, after the bad-input tests in tests/gltf/test_gltf_bad.cpp).
    tri = embedded_docs["AnimatedTriangle"]

    def variant(name, change):
        doc = json.loads(json.dumps(tri))
        change(doc)
        seeds["bad_" + name + ".gltf"] = json.dumps(doc).encode()

    variant("sampler_index", lambda d: d["animations"][0]["channels"][0].update(sampler=7))
    variant("node_index", lambda d: d["animations"][0]["channels"][0]["target"].update(node=99))
    variant("accessor_count", lambda d: d["accessors"][d["animations"][0]["samplers"][0]["output"]].update(count=1000))
    variant("accessor_offset", lambda d: d["accessors"][d["animations"][0]["samplers"][0]["input"]].update(byteOffset=1 << 30))
    variant("cubic_count", lambda d: d["animations"][0]["samplers"][0].update(interpolation="CUBICSPLINE"))
    variant("step", lambda d: d["animations"][0]["samplers"][0].update(interpolation="STEP"))
    variant("external_uri", lambda d: d["buffers"][0].update(uri="../../../etc/passwd"))
    variant("extension_required", lambda d: d.update(extensionsRequired=["KHR_draco_mesh_compression"]))
    variant("deep", lambda d: d.update(extras=json.loads("[" * 80 + "]" * 80)))
    variant("pointer", lambda d: d["animations"][0]["channels"][0]["target"].update(
        path="pointer", extensions={"KHR_animation_pointer": {"pointer": "/nodes/0/rotation"}}))
    box_doc, box_bin = glb_split(seeds["BoxAnimated_glTF-Binary.glb"])
    seeds["bad_truncated.glb"] = seeds["BoxAnimated_glTF-Binary.glb"][:len(box_bin) // 2]
    seeds["bad_glb_length.glb"] = seeds["BoxAnimated_glTF-Binary.glb"][:8] + struct.pack("<I", 1 << 31) + \
        seeds["BoxAnimated_glTF-Binary.glb"][12:]
    nan_bin = bytearray(box_bin)
    acc = box_doc["accessors"][box_doc["animations"][0]["samplers"][0]["output"]]
    view = box_doc["bufferViews"][acc["bufferView"]]
    struct.pack_into("<f", nan_bin, view.get("byteOffset", 0) + acc.get("byteOffset", 0), float("nan"))
    seeds["bad_nan_value.glb"] = glb_join(box_doc, bytes(nan_bin))
    times_bin = bytearray(box_bin)
    acc = box_doc["accessors"][box_doc["animations"][0]["samplers"][0]["input"]]
    view = box_doc["bufferViews"][acc["bufferView"]]
    at = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
    struct.pack_into("<ff", times_bin, at, 2.0, 1.0)
    seeds["bad_times_decreasing.glb"] = glb_join(box_doc, bytes(times_bin))
    return seeds


def sparse_doc(indices=(1, 3), index_format="H", values=(10, 11, 12, 30, 31, 32), with_base=True, rotation=False):
    """A translation (or rotation) animated over 5 keys whose output accessor is sparse (3.6.2.3):
    base element e (e, 2e, -e) from bufferView 1 (zeros without it), elements `indices` (packed as
    `index_format`: B, H or I) replaced by `values`. After tests/gltf/sparse_files.hpp."""
    blocks = [struct.pack("<5f", 0, 1, 2, 3, 4)]
    if rotation:
        blocks.append(struct.pack("<20h", *([0, 0, 0, 32767] * 5)))
    else:
        blocks.append(struct.pack("<15f", *[c for e in range(5) for c in (e, 2 * e, -e)]))
    blocks.append(struct.pack("<%d%s" % (len(indices), index_format), *indices))
    blocks.append(struct.pack("<%d%s" % (len(values), "h" if rotation else "f"), *values))
    data, views = b"", []
    for block in blocks:
        data += b"\0" * (-len(data) % 4)
        views.append({"buffer": 0, "byteOffset": len(data), "byteLength": len(block)})
        data += block
    component = {"B": 5121, "H": 5123, "I": 5125}[index_format]
    output = {"componentType": 5122 if rotation else 5126, "count": 5, "type": "VEC4" if rotation else "VEC3",
              "sparse": {"count": len(indices), "indices": {"bufferView": 2, "componentType": component},
                         "values": {"bufferView": 3}}}
    if rotation:
        output["normalized"] = True
    if with_base:
        output["bufferView"] = 1
    return {
        "asset": {"version": "2.0"},
        "buffers": [{"byteLength": len(data),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()}],
        "bufferViews": views,
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 5, "type": "SCALAR", "min": [0], "max": [4]},
                      output],
        "nodes": [{"name": "moved"}],
        "animations": [{"samplers": [{"input": 0, "output": 1, "interpolation": "LINEAR"}],
                        "channels": [{"sampler": 0, "target": {"node": 0,
                                                               "path": "rotation" if rotation else "translation"}}]}],
    }


def sparse_seeds():
    """Sparse accessors, valid (every index type, no base, a GLB, normalized rotations) and one bad
    variant per rule of tests/gltf/test_gltf_sparse.cpp."""
    seeds = {}

    def add(name, doc):
        seeds[name + ".gltf"] = json.dumps(doc).encode()

    def bad(name, change, **kwargs):
        doc = sparse_doc(**kwargs)
        change(doc)
        add("bad_sparse_" + name, doc)

    def sparse(doc):
        return doc["accessors"][1]["sparse"]

    add("sparse_ushort", sparse_doc())
    add("sparse_ubyte_no_base", sparse_doc(indices=(0, 4), index_format="B", values=(1, 2, 3, 5, 6, 7), with_base=False))
    add("sparse_uint_all", sparse_doc(indices=(0, 1, 2, 3, 4), index_format="I", values=tuple(range(100, 115))))
    add("sparse_rotation_normalized", sparse_doc(indices=(1, 2), rotation=True,
                                                 values=(0, 23170, 0, 23170, -32768, 0, 0, 0)))
    doc = sparse_doc()
    data = base64.b64decode(doc["buffers"][0].pop("uri").split(",", 1)[1])
    seeds["sparse_ushort.glb"] = glb_join(doc, data)
    bad("index_out_of_range", lambda d: None, indices=(1, 5))
    bad("index_not_increasing", lambda d: None, indices=(3, 1))
    bad("index_repeated", lambda d: None, indices=(2, 2), index_format="B")
    bad("index_type_float", lambda d: sparse(d)["indices"].update(componentType=5126))
    bad("count_zero", lambda d: sparse(d).update(count=0))
    bad("count_over_accessor", lambda d: None, indices=(0, 1, 2, 3, 4, 5), values=(1,) * 18)
    bad("count_past_view", lambda d: sparse(d).update(count=3))
    bad("offset_past_view", lambda d: sparse(d)["indices"].update(byteOffset=(1 << 31) - 2))
    bad("offset_2p32", lambda d: sparse(d)["values"].update(byteOffset=1 << 32))
    bad("count_2p32", lambda d: sparse(d).update(count=(1 << 32) + 2))
    bad("offset_misaligned", lambda d: sparse(d)["values"].update(byteOffset=2))
    bad("missing_view", lambda d: sparse(d)["indices"].pop("bufferView"))
    bad("missing_values", lambda d: sparse(d).pop("values"))
    bad("view_out_of_range", lambda d: sparse(d)["values"].update(bufferView=9))
    bad("view_stride", lambda d: d["bufferViews"][2].update(byteStride=4))
    bad("not_object", lambda d: d["accessors"][1].update(sparse=[]))
    return seeds


def write(target, seeds):
    folder = os.path.join(CORPUS, target)
    os.makedirs(folder, exist_ok=True)
    for name, data in seeds.items():
        with open(os.path.join(folder, name), "wb") as f:
            f.write(data)


def main():
    paths = numeric_paths()
    write("builder_numerics", {**numeric_paths(hostile=True), **hostile_paths()})
    write("arc_length", {k: v for k, v in paths.items() if not k.startswith("step")})
    write("export_roundtrip", roundtrip_seeds())
    write("gltf_import", {**gltf_seeds(), **sparse_seeds()})


if __name__ == "__main__":
    main()
