"""Reading a TensorFlow.js graph model (model.json + weight shards) into plain Python data.

The tfjs "graph-model" format is a TF GraphDef written as JSON (`modelTopology.node`) plus a
`weightsManifest` that lists every Const tensor's name, shape and dtype in the order its bytes
appear in the concatenated .bin shards. Weights may be stored as float16
(`quantization.dtype == "float16"`) or affine-quantised to uint8/uint16
(`value = q * scale + min`, tfjs-converter's `quantization` block). Both decode to float32 here.

Used by both tfjs_to_onnx.py (the converter) and tfjs_reference.py (the NumPy executor), so both
read exactly the same numbers.
"""
import base64
import json
import os

import numpy as np


class TfjsError(Exception):
    pass


class Node:
    __slots__ = ("name", "op", "inputs", "attrs")

    def __init__(self, name, op, inputs, attrs):
        self.name = name
        self.op = op
        self.inputs = inputs  # list of (producer name, output index); control inputs dropped
        self.attrs = attrs

    def __repr__(self):
        return f"Node({self.op} {self.name})"


class Graph:
    def __init__(self, nodes, consts, signature, source):
        self.nodes = nodes            # name -> Node, non-Const nodes only
        self.order = list(nodes)      # file order (tfjs writes producers before consumers)
        self.consts = consts          # name -> np.ndarray
        self.signature = signature
        self.source = source

    def placeholders(self):
        return [n for n in self.nodes.values() if n.op == "Placeholder"]


def _decode_attr(v):
    """One AttrValue in its JSON form -> a Python value."""
    if "s" in v:
        return base64.b64decode(v["s"]).decode("utf-8")
    if "i" in v:
        return int(v["i"])
    if "f" in v:
        return float(v["f"])
    if "b" in v:
        return bool(v["b"])
    if "type" in v:
        return v["type"]
    if "shape" in v:
        return [int(d.get("size", -1)) for d in v["shape"].get("dim", [])]
    if "list" in v:
        lst = v["list"]
        if "i" in lst:
            return [int(x) for x in lst["i"]]
        if "s" in lst:
            return [base64.b64decode(x).decode("utf-8") for x in lst["s"]]
        if "f" in lst:
            return [float(x) for x in lst["f"]]
        return []
    if "tensor" in v:
        return v["tensor"]
    return None


def _parse_input(ref):
    if ":" in ref:
        name, idx = ref.rsplit(":", 1)
        return name, int(idx)
    return ref, 0


_NP_DTYPES = {"float32": np.float32, "int32": np.int32, "bool": np.bool_}


def _read_weights(manifest, folder):
    consts = {}
    for group in manifest:
        blob = b"".join(open(os.path.join(folder, p), "rb").read() for p in group["paths"])
        offset = 0
        for w in group["weights"]:
            shape = [int(s) for s in w["shape"]]
            count = int(np.prod(shape)) if shape else 1
            q = w.get("quantization")
            if q is None:
                dtype = _NP_DTYPES.get(w["dtype"])
                if dtype is None:
                    raise TfjsError(f"{w['name']}: unsupported weight dtype {w['dtype']}")
                size = np.dtype(dtype).itemsize * count
                arr = np.frombuffer(blob, dtype, count, offset).copy()
            elif q["dtype"] == "float16":
                size = 2 * count
                arr = np.frombuffer(blob, "<f2", count, offset).astype(np.float32)
            elif q["dtype"] in ("uint8", "uint16"):
                qt = np.uint8 if q["dtype"] == "uint8" else np.dtype("<u2")
                size = np.dtype(qt).itemsize * count
                raw = np.frombuffer(blob, qt, count, offset)
                # tfjs-converter's affine quantisation: value = q * scale + min.
                arr = (raw.astype(np.float32) * np.float32(q["scale"]) + np.float32(q["min"]))
                if w["dtype"] == "int32":
                    arr = np.round(arr).astype(np.int32)
            else:
                raise TfjsError(f"{w['name']}: unsupported quantisation {q['dtype']}")
            if offset + size > len(blob):
                raise TfjsError(f"{w['name']}: weight shards too short ({len(blob)} bytes)")
            consts[w["name"]] = arr.reshape(shape)
            offset += size
        if offset != len(blob):
            raise TfjsError(f"weight shards {group['paths']}: {len(blob) - offset} bytes unused")
    return consts


def _inline_tensor(t):
    dtype = t.get("dtype", "DT_FLOAT")
    shape = [int(d.get("size", 1)) for d in t.get("tensorShape", {}).get("dim", [])]
    npt = {"DT_FLOAT": np.float32, "DT_INT32": np.int32, "DT_BOOL": np.bool_}.get(dtype)
    if npt is None:
        raise TfjsError(f"inline tensor of type {dtype} is not supported")
    if "tensorContent" in t:
        arr = np.frombuffer(base64.b64decode(t["tensorContent"]), npt).copy()
    else:
        vals = t.get("floatVal") or t.get("intVal") or t.get("boolVal") or []
        arr = np.array(vals, npt)
        n = int(np.prod(shape)) if shape else 1
        if arr.size == 1 and n > 1:
            arr = np.full(n, arr[0], npt)
    return arr.reshape(shape)


def load(json_path):
    """Parses model.json and its shards. Raises TfjsError naming the file on malformed input."""
    try:
        with open(json_path, "r", encoding="utf-8") as f:
            model = json.load(f)
    except (OSError, json.JSONDecodeError) as e:
        raise TfjsError(f"{json_path}: {e}") from e
    if model.get("format") != "graph-model":
        raise TfjsError(f"{json_path}: format '{model.get('format')}' is not a tfjs graph-model")
    folder = os.path.dirname(os.path.abspath(json_path))
    consts = _read_weights(model["weightsManifest"], folder)
    nodes = {}
    for n in model["modelTopology"]["node"]:
        attrs = {k: _decode_attr(v) for k, v in n.get("attr", {}).items()}
        if n["op"] == "Const":
            if n["name"] not in consts:
                if isinstance(attrs.get("value"), dict):
                    consts[n["name"]] = _inline_tensor(attrs["value"])
                else:
                    raise TfjsError(f"{json_path}: Const {n['name']} has no value")
            continue
        inputs = [_parse_input(i) for i in n.get("input", []) if not i.startswith("^")]
        nodes[n["name"]] = Node(n["name"], n["op"], inputs, attrs)
    return Graph(nodes, consts, model.get("signature", {}), json_path)


def needed_nodes(graph, outputs, given=()):
    """Names of the non-Const nodes the given outputs depend on, producers first; the walk stops
    at the nodes in `given` (their values are supplied, not computed)."""
    seen, order = set(), []

    def visit(name):
        # Iterative depth-first walk: MoveNet's graph is deep enough to hit Python's recursion limit.
        stack = [(name, False)]
        while stack:
            cur, done = stack.pop()
            if done:
                order.append(cur)
                continue
            if cur in seen or cur in graph.consts:
                continue
            if cur not in graph.nodes:
                raise TfjsError(f"{graph.source}: tensor {cur} is not produced by any node")
            seen.add(cur)
            stack.append((cur, True))
            if cur in given:
                continue
            for src, _ in reversed(graph.nodes[cur].inputs):
                stack.append((src, False))

    for o in outputs:
        visit(o)
    return order
