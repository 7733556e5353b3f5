#!/usr/bin/python3
"""Converts a TensorFlow.js graph model to an ONNX model that OpenCV 4.6 DNN imports.

    /usr/bin/python3 tfjs_to_onnx.py SPEC SRC_DIR OUT.onnx

SPEC is a key of model_specs.SPECS (movenet-multipose, posenet); SRC_DIR holds the tfjs
model.json and .bin shards. Runs on Debian's python3-onnx + python3-numpy only.

What the conversion does (and why):
- TF tensors are NHWC, OpenCV DNN wants NCHW: every 4D tensor is carried as NCHW, constants that
  broadcast over channels ([1,1,1,C]) become [1,C,1,1], ConcatV2 axes are remapped.
- Conv weights HWIO -> OIHW; depthwise [kh,kw,C,M] -> [C*M,1,kh,kw] with group C (TF's output
  channel order c*M + m).
- TF "SAME" padding is made explicit at conversion, since the input size is fixed: total
  max((out-1)*s + k - in, 0), the odd pixel after (bottom/right), so stride-2 layers on even sizes
  get asymmetric pads [0,0,1,1].
- _FusedConv2D / FusedDepthwiseConv2dNative carry BiasAdd and Relu/Relu6. Relu6 becomes Clip in its
  attribute form (min=0, max=6): OpenCV 4.6's importer accepts only that form (Clip with min/max
  as inputs, opset >= 11, fails to import). The attribute form belongs to opset <= 10, while
  Resize with sizes and no scales needs opset 13, so `--relu6 relu-sub` writes relu(x) - relu(x - 6)
  instead, which is valid in every opset (slower: three layers instead of one fused clip).
- ResizeBilinear(half_pixel_centers) -> Resize(mode=linear, coordinate_transformation_mode=
  half_pixel) with the output sizes computed at conversion (the TF graph computes them from Shape).
- The graph is cut at the spec's outputs; nothing past them is converted.
The output is deterministic: same inputs -> byte-identical file (no time stamps, fixed order).
"""
import argparse
import os
import sys

import numpy as np
import onnx
from onnx import TensorProto, helper, numpy_helper

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from model_specs import SPECS  # noqa: E402
from tfjs_graph import TfjsError, load, needed_nodes  # noqa: E402
from tfjs_reference import _run_node, same_padding  # noqa: E402

OPSET = 13


class Converter:
    def __init__(self, graph, relu6_mode):
        self.g = graph
        self.relu6_mode = relu6_mode
        self.nodes, self.inits = [], []
        self.onnx_name = {}   # TF tensor "name:k" -> ONNX tensor name
        self.shape = {}       # TF tensor "name:k" -> NHWC shape (static)
        self.folded = {}      # TF tensor "name:k" -> constant value (shape arithmetic)
        self.counter = 0

    # --- helpers -----------------------------------------------------------------------------
    def fresh(self, base):
        self.counter += 1
        return f"{base}__{self.counter}"

    def init(self, base, array):
        name = self.fresh(base)
        self.inits.append(numpy_helper.from_array(np.ascontiguousarray(array), name))
        return name

    def node(self, op, inputs, base, **attrs):
        out = self.fresh(base)
        self.nodes.append(helper.make_node(op, inputs, [out], name=out, **attrs))
        return out

    def key(self, src, k=0):
        return f"{src}:{k}"

    def value(self, src, k=0):
        """A constant or a shape-derived tensor's value, or None if it depends on data."""
        if src in self.g.consts:
            return self.g.consts[src]
        kk = self.key(src, k)
        if kk in self.folded:
            return self.folded[kk]
        n = self.g.nodes[src]
        if n.op == "Shape":
            inp = self.key(*n.inputs[0])
            if inp in self.shape:
                return np.array(self.shape[inp], np.int32)
            return None
        if n.op == "Placeholder":
            return None
        args = [self.value(s, i) for s, i in n.inputs]
        if any(a is None for a in args):
            return None
        out = _run_node(n, args)
        for i, o in enumerate(out):
            self.folded[self.key(src, i)] = o
        return self.folded[kk]

    def operand(self, src, k, like_shape):
        """An Add/Sub/Mul operand as an ONNX name: a tensor, or a constant laid out as NCHW."""
        kk = self.key(src, k)
        if kk in self.onnx_name:
            return self.onnx_name[kk]
        v = self.value(src, k)
        if v is None:
            raise TfjsError(f"operand {src} is not available")
        v = np.asarray(v, np.float32)
        if v.ndim == 4:
            v = v.transpose(0, 3, 1, 2)
        elif v.ndim == 1 and len(like_shape) == 4:
            v = v.reshape(1, -1, 1, 1)
        elif v.ndim not in (0, 1):
            raise TfjsError(f"constant {src} of shape {v.shape} cannot be broadcast in NCHW")
        return self.init(src.split("/")[-1], v)

    # --- ops ---------------------------------------------------------------------------------
    def relu6(self, x, base):
        if self.relu6_mode == "clip":
            return self.node("Clip", [x], base, min=0.0, max=6.0)
        six = self.init("six", np.array(6.0, np.float32))
        a = self.node("Relu", [x], base)
        b = self.node("Relu", [self.node("Sub", [x, six], base)], base)
        return self.node("Sub", [a, b], base)

    def conv(self, n, x, in_shape, w, bias, depthwise):
        a = n.attrs
        if a.get("data_format", "NHWC") != "NHWC":
            raise TfjsError(f"{n.name}: data_format {a['data_format']} is not supported")
        kh, kw = w.shape[0], w.shape[1]
        sh, sw = a["strides"][1], a["strides"][2]
        dh, dw = a.get("dilations", [1, 1, 1, 1])[1:3]
        if a["padding"] == "SAME":
            pt, pb = same_padding(in_shape[1], kh, sh, dh)
            pl, pr = same_padding(in_shape[2], kw, sw, dw)
        elif a["padding"] == "VALID":
            pt = pb = pl = pr = 0
        else:
            raise TfjsError(f"{n.name}: padding {a['padding']} is not supported")
        c = in_shape[3]
        if depthwise:
            mult = w.shape[3]
            w_oihw = w.transpose(2, 3, 0, 1).reshape(c * mult, 1, kh, kw)
            group, out_c = c, c * mult
        else:
            w_oihw = w.transpose(3, 2, 0, 1)
            group, out_c = 1, w.shape[3]
        layer = (n.name.split("/")[-2:] + [n.name])[0]
        inputs = [x, self.init(layer + "_w", w_oihw.astype(np.float32))]
        if bias is not None:
            inputs.append(self.init(layer + "_b", bias.astype(np.float32)))
        y = self.node("Conv", inputs, "conv", kernel_shape=[kh, kw], strides=[sh, sw],
                      dilations=[dh, dw], pads=[pt, pl, pb, pr], group=group)
        oh = (in_shape[1] + pt + pb - ((kh - 1) * dh + 1)) // sh + 1
        ow = (in_shape[2] + pl + pr - ((kw - 1) * dw + 1)) // sw + 1
        return y, [in_shape[0], oh, ow, out_c]

    def convert_node(self, n):
        a, op = n.attrs, n.op
        data_inputs = [self.key(s, k) for s, k in n.inputs if self.key(s, k) in self.onnx_name]
        out_key = self.key(n.name)
        if op in ("Shape", "StridedSlice", "Pack") or (op in ("Mul", "Cast") and not data_inputs):
            return  # shape arithmetic: folded on demand by value()
        if op in ("Identity", "Cast"):
            src = data_inputs[0]
            self.onnx_name[out_key], self.shape[out_key] = self.onnx_name[src], self.shape[src]
            return
        x = self.onnx_name[data_inputs[0]] if data_inputs else None
        xs = self.shape[data_inputs[0]] if data_inputs else None
        if op in ("_FusedConv2D", "FusedDepthwiseConv2dNative", "Conv2D", "DepthwiseConv2dNative"):
            fused = a.get("fused_ops", [])
            bias = None
            if op.startswith(("_Fused", "Fused")):
                if not fused or fused[0] != "BiasAdd":
                    raise TfjsError(f"{n.name}: fused ops {fused} are not supported")
                bias = self.value(*n.inputs[2])
            w = self.value(*n.inputs[1])
            y, ys = self.conv(n, x, xs, w, bias, depthwise="Depthwise" in op)
            for f in fused[1:]:
                if f == "Relu":
                    y = self.node("Relu", [y], "relu")
                elif f == "Relu6":
                    y = self.relu6(y, "relu6")
                else:
                    raise TfjsError(f"{n.name}: fused op {f} is not supported")
        elif op in ("AddV2", "Add", "Sub", "Mul"):
            onnx_op = {"AddV2": "Add", "Add": "Add", "Sub": "Sub", "Mul": "Mul"}[op]
            ins = [self.operand(s, k, xs) for s, k in n.inputs]
            y, ys = self.node(onnx_op, ins, onnx_op.lower()), xs
        elif op in ("Relu", "Sigmoid"):
            y, ys = self.node(op, [x], op.lower()), xs
        elif op == "Relu6":
            y, ys = self.relu6(x, "relu6"), xs
        elif op == "ResizeBilinear":
            if a.get("align_corners") or not a.get("half_pixel_centers"):
                raise TfjsError(f"{n.name}: only half-pixel ResizeBilinear is supported")
            size = self.value(*n.inputs[1])
            if size is None:
                raise TfjsError(f"{n.name}: output size is not computable at conversion")
            h, w = (int(s) for s in np.ravel(size))
            roi = self.init("roi", np.zeros(0, np.float32))
            sizes = self.init("sizes", np.array([xs[0], xs[3], h, w], np.int64))
            y = self.node("Resize", [x, roi, "", sizes], "resize", mode="linear",
                          coordinate_transformation_mode="half_pixel")
            ys = [xs[0], h, w, xs[3]]
        elif op == "MaxPool":
            kh, kw, sh, sw = a["ksize"][1], a["ksize"][2], a["strides"][1], a["strides"][2]
            pt, pb = same_padding(xs[1], kh, sh) if a["padding"] == "SAME" else (0, 0)
            pl, pr = same_padding(xs[2], kw, sw) if a["padding"] == "SAME" else (0, 0)
            y = self.node("MaxPool", [x], "maxpool", kernel_shape=[kh, kw], strides=[sh, sw],
                          pads=[pt, pl, pb, pr])
            ys = [xs[0], (xs[1] + pt + pb - kh) // sh + 1, (xs[2] + pl + pr - kw) // sw + 1, xs[3]]
        elif op == "ConcatV2":
            axis = int(self.value(*n.inputs[-1]))
            axis = axis % 4
            ins = [self.onnx_name[self.key(s, k)] for s, k in n.inputs[:-1]]
            y = self.node("Concat", ins, "concat", axis=[0, 2, 3, 1][axis])
            ys = list(xs)
            ys[axis] = sum(self.shape[self.key(s, k)][axis] for s, k in n.inputs[:-1])
        else:
            raise TfjsError(f"{n.name}: op {op} is not supported by the converter")
        self.onnx_name[out_key], self.shape[out_key] = y, ys

    def convert(self, spec):
        ph = spec["placeholder"]
        h, w = spec["input_hw"]
        self.onnx_name[self.key(ph)] = "input"
        c = spec.get("input_channels", 3)
        self.shape[self.key(ph)] = [1, h, w, c]
        for name in needed_nodes(self.g, list(spec["outputs"].values())):
            if name != ph:
                self.convert_node(self.g.nodes[name])
        outputs = []
        for out_name, tf_name in spec["outputs"].items():
            src = self.onnx_name[self.key(tf_name)]
            self.nodes.append(helper.make_node("Identity", [src], [out_name], name=out_name))
            s = self.shape[self.key(tf_name)]
            outputs.append(helper.make_tensor_value_info(out_name, TensorProto.FLOAT,
                                                         [s[0], s[3], s[1], s[2]]))
        inp = helper.make_tensor_value_info("input", TensorProto.FLOAT, [1, c, h, w])
        graph = helper.make_graph(self.nodes, spec["json"].replace(".json", ""), [inp], outputs,
                                  initializer=self.inits)
        model = helper.make_model(graph, producer_name="mvskel tfjs_to_onnx",
                                  opset_imports=[helper.make_opsetid("", OPSET)])
        model.ir_version = 6
        return model


def convert(spec_name, src_dir, relu6_mode="clip"):
    spec = SPECS[spec_name]
    graph = load(os.path.join(src_dir, spec["json"]))
    return Converter(graph, relu6_mode).convert(spec)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("spec", choices=sorted(SPECS))
    ap.add_argument("src_dir")
    ap.add_argument("out")
    ap.add_argument("--relu6", choices=["clip", "relu-sub"], default="clip")
    args = ap.parse_args()
    try:
        model = convert(args.spec, args.src_dir, args.relu6)
    except TfjsError as e:
        sys.exit(f"tfjs_to_onnx: {e}")
    if args.relu6 == "relu-sub":
        onnx.checker.check_model(model)
    tmp = args.out + ".tmp"
    with open(tmp, "wb") as f:
        f.write(model.SerializeToString())
    os.replace(tmp, args.out)
    print(f"tfjs_to_onnx: {args.spec} -> {args.out} ({len(model.graph.node)} nodes)")


if __name__ == "__main__":
    main()
