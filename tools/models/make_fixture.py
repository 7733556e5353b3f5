#!/usr/bin/python3
"""Writes the agreement fixture of a model: a fixed input and the NumPy reference's outputs.

    /usr/bin/python3 make_fixture.py SPEC SRC_DIR OUT_DIR

Produces OUT_DIR/<spec>.fixture.json (the index) and OUT_DIR/<spec>.fixture.bin (float32,
little-endian). Every tensor is stored NCHW, as the ONNX model takes and gives it, so the C++ test
(tests/cnn/model_agreement_test.cpp) compares without re-laying out. For MoveNet the graph's own
decoded output (1x6x56) is stored too: the C++ decoder is checked against it.

The input is deterministic (seeded PCG64, whose stream NumPy keeps stable across versions): smooth
colour gradients plus noise and a few bright discs, integer-valued for MoveNet's int32 input.
"""
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from model_specs import SPECS  # noqa: E402
from tfjs_graph import load  # noqa: E402
from tfjs_reference import run  # noqa: E402

SEED = 20261214
# Bumped whenever the fixture's content changes, so fetch-models.sh remakes stale fixtures.
FORMAT = 2


def fixed_input(h, w):
    """An RGB image in 0..255 (float64), NHWC with N = 1."""
    rng = np.random.Generator(np.random.PCG64(SEED))
    yy, xx = np.meshgrid(np.arange(h) / h, np.arange(w) / w, indexing="ij")
    img = np.stack([128 + 100 * np.sin(6 * xx + 2 * yy), 128 + 100 * np.cos(5 * yy),
                    128 + 100 * np.sin(4 * (xx + yy))], axis=-1)
    for _ in range(4):
        cy, cx, r = rng.uniform(0.2, 0.8), rng.uniform(0.2, 0.8), rng.uniform(0.05, 0.15)
        disc = (yy - cy) ** 2 + (xx - cx) ** 2 < r * r
        img[disc] = rng.uniform(0, 255, 3)
    img += rng.normal(0, 12, img.shape)
    return np.clip(np.round(img), 0, 255)[None]


def nchw(a):
    a = np.asarray(a, np.float32)
    return a.transpose(0, 3, 1, 2) if a.ndim == 4 else a


def decode_case(graph, spec, results):
    """The graph's own decoding run on heads with boosted heatmaps, so that keypoint scores pass
    the threshold and the person-score path is exercised too (the fixed input shows nobody).
    Centre and keypoint heatmaps become h**0.5 (still in (0, 1), same peaks)."""
    boosted = dict((k, results[v]) for k, v in spec["outputs"].items())
    for name in ("center", "keypoint_heatmap"):
        boosted[name] = (boosted[name].astype(np.float64) ** 0.5).astype(np.float32)
    feeds = {spec["outputs"][k]: v for k, v in boosted.items()}
    final = run(graph, feeds, [spec["reference_final"]])[spec["reference_final"]]
    return [("boosted_" + k, nchw(v)) for k, v in boosted.items()] + [("boosted_reference_final", nchw(final))]


def make(spec_name, src_dir, out_dir):
    spec = SPECS[spec_name]
    graph = load(os.path.join(src_dir, spec["json"]))
    h, w = spec["input_hw"]
    pixels = fixed_input(h, w)
    if spec["input_dtype"] == "int32":
        feed, onnx_input = pixels.astype(np.int32), pixels
    else:
        lo, hi = spec["input_range"]
        feed = pixels / 255.0 * (hi - lo) + lo
        onnx_input = feed
    wanted = dict(spec["outputs"])
    if spec["reference_final"]:
        wanted["reference_final"] = spec["reference_final"]
    results = run(graph, {spec["placeholder"]: feed}, list(wanted.values()),
                  round_to_float32=set(spec["outputs"].values()))
    tensors = [("input", nchw(onnx_input))] + [(k, nchw(results[v])) for k, v in wanted.items()]
    if spec["reference_final"]:
        tensors += decode_case(graph, spec, results)
    index, blobs, offset = {"model": spec_name, "format": FORMAT, "seed": SEED, "tensors": {}}, [], 0
    for name, arr in tensors:
        arr = np.ascontiguousarray(arr, "<f4")
        index["tensors"][name] = {"shape": list(arr.shape), "offset_floats": offset,
                                  "layout": "NCHW" if arr.ndim == 4 else "as graph"}
        blobs.append(arr.tobytes())
        offset += arr.size
    base = os.path.join(out_dir, f"{spec_name}.fixture")
    for path, data in ((base + ".bin", b"".join(blobs)),
                       (base + ".json", (json.dumps(index, indent=1) + "\n").encode())):
        tmp = path + ".tmp"
        with open(tmp, "wb") as f:
            f.write(data)
        os.replace(tmp, path)
    print(f"make_fixture: {spec_name} -> {base}.{{json,bin}}")


if __name__ == "__main__":
    if len(sys.argv) != 4 or sys.argv[1] not in SPECS:
        sys.exit(f"usage: make_fixture.py {{{','.join(sorted(SPECS))}}} SRC_DIR OUT_DIR")
    make(*sys.argv[1:])
