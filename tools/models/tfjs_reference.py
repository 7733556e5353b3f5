"""A NumPy executor of TensorFlow.js graph models: the reference the ONNX conversion is checked
against.

It runs the ORIGINAL graph (NHWC, TF op semantics, the weights as tfjs stores them), independently
of the converter's NCHW rewriting, so a layout or padding mistake in tfjs_to_onnx.py shows up as a
disagreement. Convolutions are computed in float64 (the reference should be more exact than the
float32 engine it judges); tensors named in `round_to_float32` are rounded to float32 when produced,
so everything computed from them (MoveNet's in-graph decoding: TopK, GatherNd, thresholds) sees the
same float32 numbers the C++ decoder will be given.

Only the ops MoveNet MultiPose and PoseNet use are implemented; any other op is an error.
"""
import numpy as np

from tfjs_graph import TfjsError, needed_nodes

_TF_DTYPES = {"DT_FLOAT": np.float32, "DT_INT32": np.int32, "DT_INT64": np.int64, "DT_BOOL": np.bool_}


def same_padding(in_size, kernel, stride, dilation=1):
    """TF 'SAME' padding: output ceil(in / stride), the odd pixel of padding goes after."""
    k = (kernel - 1) * dilation + 1
    out = -(-in_size // stride)
    total = max((out - 1) * stride + k - in_size, 0)
    return total // 2, total - total // 2


def _pad_for(x, kh, kw, sh, sw, padding):
    if padding == "VALID":
        return x
    if padding != "SAME":
        raise TfjsError(f"padding {padding} is not supported")
    pt, pb = same_padding(x.shape[1], kh, sh)
    pl, pr = same_padding(x.shape[2], kw, sw)
    return np.pad(x, ((0, 0), (pt, pb), (pl, pr), (0, 0)))


def _windows(x, kh, kw, sh, sw):
    win = np.lib.stride_tricks.sliding_window_view(x, (kh, kw), axis=(1, 2))
    return win[:, ::sh, ::sw]  # N, H', W', C, kh, kw


def conv2d(x, w, strides, padding):
    """TF Conv2D: x NHWC, w HWIO."""
    kh, kw = w.shape[:2]
    sh, sw = strides[1], strides[2]
    x = _pad_for(x.astype(np.float64), kh, kw, sh, sw, padding)
    w = w.astype(np.float64)
    if kh == 1 and kw == 1:
        x = x[:, ::sh, ::sw]
        return x @ w[0, 0]
    return np.einsum("nhwcij,ijco->nhwo", _windows(x, kh, kw, sh, sw), w, optimize=True)


def depthwise_conv2d(x, w, strides, padding):
    """TF DepthwiseConv2dNative: w is [kh, kw, C, multiplier]; output channel c*M + m."""
    kh, kw, c, mult = w.shape
    sh, sw = strides[1], strides[2]
    x = _pad_for(x.astype(np.float64), kh, kw, sh, sw, padding)
    out = np.einsum("nhwcij,ijcm->nhwcm", _windows(x, kh, kw, sh, sw), w.astype(np.float64),
                    optimize=True)
    return out.reshape(out.shape[0], out.shape[1], out.shape[2], c * mult)


def _activation(y, fused_ops, name):
    for op in fused_ops[1:]:
        if op == "Relu":
            y = np.maximum(y, 0)
        elif op == "Relu6":
            y = np.clip(y, 0, 6)
        else:
            raise TfjsError(f"{name}: fused op {op} is not supported")
    return y


def resize_bilinear_half_pixel(x, out_h, out_w):
    """TF ResizeBilinear(half_pixel_centers=True, align_corners=False), x NHWC."""
    def axis(in_size, out_size):
        scale = in_size / out_size
        src = (np.arange(out_size) + 0.5) * scale - 0.5
        lo = np.floor(src)
        frac = src - lo
        i0 = np.clip(lo, 0, in_size - 1).astype(np.int64)
        i1 = np.clip(lo + 1, 0, in_size - 1).astype(np.int64)
        return i0, i1, frac

    y0, y1, fy = axis(x.shape[1], out_h)
    x0, x1, fx = axis(x.shape[2], out_w)
    fy = fy[None, :, None, None]
    fx = fx[None, None, :, None]
    top = x[:, y0][:, :, x0] * (1 - fx) + x[:, y0][:, :, x1] * fx
    bottom = x[:, y1][:, :, x0] * (1 - fx) + x[:, y1][:, :, x1] * fx
    return top * (1 - fy) + bottom * fy


def max_pool(x, ksize, strides, padding):
    kh, kw, sh, sw = ksize[1], ksize[2], strides[1], strides[2]
    if padding == "SAME":
        pt, pb = same_padding(x.shape[1], kh, sh)
        pl, pr = same_padding(x.shape[2], kw, sw)
        x = np.pad(x, ((0, 0), (pt, pb), (pl, pr), (0, 0)), constant_values=-np.inf)
    return _windows(x, kh, kw, sh, sw).max(axis=(4, 5))


def strided_slice(x, begin, end, strides, a):
    """TF StridedSlice with its five masks, as a NumPy index."""
    idx = []
    for i in range(len(begin)):
        bit = 1 << i
        if a.get("ellipsis_mask", 0) & bit:
            idx.append(Ellipsis)
        elif a.get("new_axis_mask", 0) & bit:
            idx.append(None)
        elif a.get("shrink_axis_mask", 0) & bit:
            idx.append(int(begin[i]))
        else:
            b = None if a.get("begin_mask", 0) & bit else int(begin[i])
            e = None if a.get("end_mask", 0) & bit else int(end[i])
            idx.append(slice(b, e, int(strides[i])))
    return x[tuple(idx)]


def top_k(x, k):
    """TF TopKV2(sorted=True): equal values keep the lower index first."""
    order = np.argsort(-x, axis=-1, kind="stable")[..., :k]
    return np.take_along_axis(x, order, axis=-1), order.astype(np.int32)


def gather_nd(params, indices):
    indices = np.asarray(indices).astype(np.int64)
    return params[tuple(np.moveaxis(indices, -1, 0))]


def _run_node(n, args):
    a, op = n.attrs, n.op
    if op in ("_FusedConv2D", "FusedDepthwiseConv2dNative"):
        fused = a.get("fused_ops", [])
        if not fused or fused[0] != "BiasAdd" or len(args) != 3:
            raise TfjsError(f"{n.name}: fused ops {fused} are not supported")
        conv = conv2d if op == "_FusedConv2D" else depthwise_conv2d
        y = conv(args[0], args[1], a["strides"], a["padding"]) + args[2].astype(np.float64)
        return [_activation(y, fused, n.name)]
    if op == "Conv2D":
        return [conv2d(args[0], args[1], a["strides"], a["padding"])]
    if op == "DepthwiseConv2dNative":
        return [depthwise_conv2d(args[0], args[1], a["strides"], a["padding"])]
    simple = {
        "Identity": lambda x: x, "Sigmoid": lambda x: 1 / (1 + np.exp(-x)), "Abs": np.abs,
        "Exp": np.exp, "Reciprocal": lambda x: 1 / x, "Relu": lambda x: np.maximum(x, 0),
        "Relu6": lambda x: np.clip(x, 0, 6),
        "AddV2": np.add, "Add": np.add, "Sub": np.subtract, "Mul": np.multiply,
        "RealDiv": np.divide, "FloorDiv": np.floor_divide, "Minimum": np.minimum,
        "Maximum": np.maximum, "Less": np.less, "Greater": np.greater,
        "GreaterEqual": np.greater_equal, "Equal": np.equal, "LogicalAnd": np.logical_and,
        "SquaredDifference": lambda x, y: (x - y) ** 2, "Select": np.where,
        "Tile": np.tile, "Fill": lambda d, v: np.full(tuple(d), v),
    }
    if op in simple:
        return [np.asarray(simple[op](*args))]
    if op == "Cast":
        return [args[0].astype(_TF_DTYPES[a["DstT"]])]
    if op == "Shape":
        return [np.array(args[0].shape, np.int32)]
    if op == "Size":
        return [np.array(args[0].size, np.int32)]
    if op == "Reshape":
        return [args[0].reshape(tuple(int(s) for s in np.ravel(args[1])))]
    if op == "ExpandDims":
        return [np.expand_dims(args[0], int(args[1]))]
    if op == "Squeeze":
        return [np.squeeze(args[0], axis=tuple(a.get("squeeze_dims", [])) or None)]
    if op == "StridedSlice":
        return [strided_slice(args[0], args[1], args[2], args[3], a)]
    if op == "Pack":
        return [np.stack(args, axis=a.get("axis", 0))]
    if op == "Unpack":
        ax = a.get("axis", 0)
        return [np.take(args[0], i, axis=ax) for i in range(args[0].shape[ax])]
    if op == "Split":
        return np.split(args[1], a["num_split"], axis=int(args[0]))
    if op == "ConcatV2":
        return [np.concatenate(args[:-1], axis=int(args[-1]))]
    if op == "Range":
        return [np.arange(args[0], args[1], args[2]).astype(np.asarray(args[0]).dtype)]
    if op in ("Max", "Sum"):
        f = np.max if op == "Max" else np.sum
        return [f(args[0], axis=tuple(np.ravel(args[1]).tolist()), keepdims=a.get("keep_dims", False))]
    if op == "ArgMax":
        return [np.argmax(args[0], axis=int(args[1])).astype(np.int64)]
    if op == "AddN":
        return [sum(args[1:], args[0])]
    if op == "TopKV2":
        return list(top_k(args[0], int(args[1])))
    if op == "GatherNd":
        return [gather_nd(args[0], args[1])]
    if op == "MaxPool":
        return [max_pool(args[0], a["ksize"], a["strides"], a["padding"])]
    if op == "ResizeBilinear":
        if a.get("align_corners") or not a.get("half_pixel_centers"):
            raise TfjsError(f"{n.name}: only half-pixel ResizeBilinear is supported")
        h, w = (int(s) for s in np.ravel(args[1]))
        return [resize_bilinear_half_pixel(args[0], h, w)]
    raise TfjsError(f"{n.name}: op {op} is not supported by the reference executor")


def run(graph, feeds, outputs, round_to_float32=()):
    """Evaluates `outputs` (tensor names, 'name' or 'name:k') given `feeds` {node name: array}.
    Feeds are placeholders, or any other node whose value is then taken as given (used to run
    MoveNet's decoding subgraph on chosen head values)."""
    values = {}
    names = [o.rsplit(":", 1)[0] if ":" in o else o for o in outputs]
    for name in needed_nodes(graph, names, given=set(feeds)):
        n = graph.nodes[name]
        if name in feeds:
            values[name] = [np.asarray(feeds[name])]
            continue
        if n.op == "Placeholder":
            raise TfjsError(f"no value fed for placeholder {name}")
        args = []
        for src, k in n.inputs:
            args.append(graph.consts[src] if src in graph.consts else values[src][k])
        out = _run_node(n, args)
        if name in round_to_float32:
            out = [o.astype(np.float32) for o in out]
        values[name] = out
    result = {}
    for o in outputs:
        name, k = (o.rsplit(":", 1)[0], int(o.rsplit(":", 1)[1])) if ":" in o else (o, 0)
        result[o] = values[name][k]
    return result
