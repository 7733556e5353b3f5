#!/usr/bin/python3
"""Self-check of the converter and the reference executor, run by fetch-models.sh before converting.

The project's test programs are C++ (tests/<area>/*.cpp are globbed into GoogleTest programs), so
the Python parts check themselves here: each check compares against values worked out by hand
from the TF op definitions, so a regression fails `make models` loudly.
"""
import os
import sys

import numpy as np
import onnx

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import tfjs_reference as ref  # noqa: E402
from tfjs_graph import Graph, Node  # noqa: E402
from tfjs_to_onnx import Converter  # noqa: E402


def check(cond, what):
    if not cond:
        sys.exit(f"selfcheck FAILED: {what}")


def check_same_padding():
    # TF SAME: out = ceil(in / s); stride 2 on an even size pads only after (bottom/right).
    check(ref.same_padding(256, 3, 2) == (0, 1), "SAME 256/k3/s2 pads (0, 1)")
    check(ref.same_padding(255, 3, 2) == (1, 1), "SAME 255/k3/s2 pads (1, 1)")
    check(ref.same_padding(64, 3, 1) == (1, 1), "SAME 64/k3/s1 pads (1, 1)")
    check(ref.same_padding(385, 3, 2) == (1, 1), "SAME 385/k3/s2 pads (1, 1)")
    check(ref.same_padding(64, 5, 1) == (2, 2), "SAME 64/k5/s1 pads (2, 2)")


def check_resize():
    # Half-pixel 2x upsampling of [0, 1, 2, 3]: src = (i + 0.5)/2 - 0.5, clamped at the borders.
    x = np.arange(4, dtype=np.float64).reshape(1, 1, 4, 1)
    y = ref.resize_bilinear_half_pixel(x, 1, 8)[0, 0, :, 0]
    want = [0, 0.25, 0.75, 1.25, 1.75, 2.25, 2.75, 3]
    check(np.allclose(y, want), f"half-pixel resize {y} != {want}")


def check_conv_layouts():
    # A 3x3 depthwise conv with multiplier 2: output channel c*2 + m uses w[:, :, c, m].
    rng = np.random.Generator(np.random.PCG64(1))
    x = rng.normal(size=(1, 5, 5, 2))
    w = rng.normal(size=(3, 3, 2, 2))
    y = ref.depthwise_conv2d(x, w, [1, 1, 1, 1], "VALID")
    check(np.isclose(y[0, 0, 0, 3], np.sum(x[0, :3, :3, 1] * w[:, :, 1, 1])),
          "depthwise output channel order c*M + m")
    w2 = rng.normal(size=(3, 3, 2, 4))
    y2 = ref.conv2d(x, w2, [1, 2, 2, 1], "SAME")
    check(y2.shape == (1, 3, 3, 4), f"SAME stride-2 conv shape {y2.shape}")
    # Output (0, 0) of SAME on 5 with s2: pad 1 before, so the window starts at -1.
    xp = np.pad(x, ((0, 0), (1, 1), (1, 1), (0, 0)))
    check(np.isclose(y2[0, 0, 0, 2], np.sum(xp[0, :3, :3, :] * w2[:, :, :, 2])),
          "SAME conv window origin")


def check_slicing_and_topk():
    x = np.arange(24).reshape(2, 3, 4)
    a = {"begin_mask": 0b101, "end_mask": 0b101, "new_axis_mask": 0, "shrink_axis_mask": 0b010}
    check(np.array_equal(ref.strided_slice(x, [0, 1, 0], [0, 2, 0], [1, 1, 1], a), x[:, 1, :]),
          "StridedSlice shrink + masks")
    a = {"begin_mask": 0b011, "end_mask": 0b011, "new_axis_mask": 0b100}
    check(ref.strided_slice(x[0], [0, 0, 0], [0, 0, 0], [1, 1, 1], a).shape == (3, 4, 1),
          "StridedSlice new axis")
    v, i = ref.top_k(np.array([[0.5, 0.9, 0.5, 0.1]]), 3)
    check(i.tolist() == [[1, 0, 2]], f"TopK keeps the lower index first on ties, got {i}")


def check_converter_on_tiny_graph():
    # Input 1x6x6x2 -> fused depthwise (SAME, stride 2, relu6) -> fused 1x1 conv (relu).
    rng = np.random.Generator(np.random.PCG64(2))
    consts = {"dw": rng.normal(size=(3, 3, 2, 1)).astype(np.float32),
              "dwb": rng.normal(size=2).astype(np.float32),
              "pw": rng.normal(size=(1, 1, 2, 3)).astype(np.float32),
              "pwb": rng.normal(size=3).astype(np.float32)}
    common = {"strides": [1, 2, 2, 1], "padding": "SAME", "data_format": "NHWC",
              "dilations": [1, 1, 1, 1]}
    nodes = {"x": Node("x", "Placeholder", [], {}),
             "d": Node("d", "FusedDepthwiseConv2dNative", [("x", 0), ("dw", 0), ("dwb", 0)],
                       dict(common, fused_ops=["BiasAdd", "Relu6"])),
             "p": Node("p", "_FusedConv2D", [("d", 0), ("pw", 0), ("pwb", 0)],
                       dict(common, strides=[1, 1, 1, 1], fused_ops=["BiasAdd", "Relu"]))}
    spec = {"json": "tiny.json", "placeholder": "x", "input_hw": (6, 6), "input_channels": 2, "outputs": {"y": "p"}}
    model = Converter(Graph(nodes, consts, {}, "tiny"), "relu-sub").convert(spec)
    onnx.checker.check_model(model)
    convs = [n for n in model.graph.node if n.op_type == "Conv"]
    pads = [list(a.ints) for a in convs[0].attribute if a.name == "pads"][0]
    check(pads == [0, 0, 1, 1], f"asymmetric SAME pads for stride 2 on 6, got {pads}")
    group = [a.i for a in convs[0].attribute if a.name == "group"][0]
    check(group == 2, "depthwise conv is grouped by channel")
    out = model.graph.output[0].type.tensor_type.shape.dim
    check([d.dim_value for d in out] == [1, 3, 3, 3], "output declared NCHW 1x3x3x3")


if __name__ == "__main__":
    check_same_padding()
    check_resize()
    check_conv_layouts()
    check_slicing_and_topk()
    check_converter_on_tiny_graph()
    print("selfcheck: converter and reference checks passed")
