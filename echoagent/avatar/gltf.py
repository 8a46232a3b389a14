"""A small GLB writer on top of `pygltflib`: typed arrays in, accessors out.

    glb = GlbBuilder()
    pos = glb.accessor(positions, "f32", "VEC3", target=ARRAY_BUFFER, bounds=True)
    ...
    data = glb.to_bytes()          # a .glb / .vrm / .vrma file

Every accessor gets its own 4-byte-aligned buffer view; sparse accessors (morph targets:
most face vertices do not move for most shapes) store only the moved vertices. Output is
deterministic: the same arrays give the same bytes.
"""

from __future__ import annotations

from typing import Any, Literal

import numpy as np
import numpy.typing as npt

from echoagent import __version__

ARRAY_BUFFER = 34962
ELEMENT_ARRAY_BUFFER = 34963

Component = Literal["i8", "u8", "i16", "u16", "u32", "f32"]
_COMPONENTS: dict[str, tuple[int, str]] = {
    "i8": (5120, "<i1"), "u8": (5121, "<u1"), "i16": (5122, "<i2"), "u16": (5123, "<u2"),
    "u32": (5125, "<u4"), "f32": (5126, "<f4"),
}
_WIDTH = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}


class GlbBuilder:
    def __init__(self, generator: str = f"echoagent {__version__}") -> None:
        import pygltflib

        self._g = pygltflib
        self.gltf = pygltflib.GLTF2(asset=pygltflib.Asset(generator=generator, version="2.0"))
        self.blob = bytearray()

    def _view(self, data: bytes, target: int | None = None) -> int:
        self.blob.extend(b"\0" * (-len(self.blob) % 4))
        view = self._g.BufferView(buffer=0, byteOffset=len(self.blob), byteLength=len(data))
        if target is not None:
            view.target = target
        self.blob.extend(data)
        self.gltf.bufferViews.append(view)
        return len(self.gltf.bufferViews) - 1

    def accessor(self, array: npt.ArrayLike, component: Component, kind: str,
                 target: int | None = None, bounds: bool = False, normalized: bool = False) -> int:
        """Add ``array`` (rows of ``kind``) as an accessor; returns its index."""
        code, dtype = _COMPONENTS[component]
        a = np.ascontiguousarray(np.asarray(array).reshape(-1, _WIDTH[kind]), dtype=dtype)
        acc = self._g.Accessor(bufferView=self._view(a.tobytes(), target), componentType=code,
                               count=int(a.shape[0]), type=kind)
        if normalized:
            acc.normalized = True
        if bounds:
            acc.min, acc.max = _bounds(a)
        self.gltf.accessors.append(acc)
        return len(self.gltf.accessors) - 1

    def sparse_vec3(self, full: npt.ArrayLike, eps: float = 1e-7) -> int:
        """A float VEC3 accessor that is zero except where ``full`` moves (> eps): a
        sparse accessor with no base view, so zeros cost nothing."""
        f = np.asarray(full, dtype=np.float32).reshape(-1, 3)
        moved = np.flatnonzero(np.abs(f).max(axis=1) > eps)
        if moved.size == 0:  # a sparse accessor needs at least one entry: keep vertex 0
            moved = np.array([0])
        index_type: Component = "u16" if f.shape[0] <= 65535 else "u32"
        idx = np.ascontiguousarray(moved, dtype=_COMPONENTS[index_type][1])
        vals = np.ascontiguousarray(f[moved], dtype="<f4")
        sparse = self._g.Sparse(
            count=int(moved.size),
            indices=self._g.AccessorSparseIndices(bufferView=self._view(idx.tobytes()),
                                                  componentType=_COMPONENTS[index_type][0]),
            values=self._g.AccessorSparseValues(bufferView=self._view(vals.tobytes())),
        )
        acc = self._g.Accessor(componentType=5126, count=int(f.shape[0]), type="VEC3", sparse=sparse,
                               byteOffset=None)  # no base view: byteOffset must be absent
        acc.min, acc.max = _bounds(f)
        self.gltf.accessors.append(acc)
        return len(self.gltf.accessors) - 1

    def add(self, kind: str, obj: Any) -> int:
        """Append ``obj`` to ``gltf.<kind>`` (e.g. "nodes"); returns its index."""
        items: list[Any] = getattr(self.gltf, kind)
        items.append(obj)
        return len(items) - 1

    def to_bytes(self) -> bytes:
        self.blob.extend(b"\0" * (-len(self.blob) % 4))
        self.gltf.buffers = [self._g.Buffer(byteLength=len(self.blob))]
        self.gltf.set_binary_blob(bytes(self.blob))
        return b"".join(self.gltf.save_to_bytes())


def _bounds(a: npt.NDArray[Any]) -> tuple[list[float], list[float]]:
    lo = a.min(axis=0)
    hi = a.max(axis=0)
    if a.dtype.kind == "f":
        return [float(x) for x in lo], [float(x) for x in hi]
    return [int(x) for x in lo], [int(x) for x in hi]


def read_glb(data: bytes) -> tuple[dict[str, Any], bytes]:
    """(JSON chunk, BIN chunk) of a GLB; raises ValueError on anything else."""
    import json
    import struct

    if len(data) < 20 or data[:4] != b"glTF":
        raise ValueError("not a GLB file (no glTF magic)")
    version, length = struct.unpack_from("<II", data, 4)
    if version != 2:
        raise ValueError(f"GLB version {version}; only 2 is supported")
    if length > len(data):
        raise ValueError(f"GLB says it has {length} bytes; the file has {len(data)} (truncated?)")
    n, kind = struct.unpack_from("<I4s", data, 12)
    if kind != b"JSON":
        raise ValueError("GLB's first chunk is not JSON")
    doc = json.loads(data[20:20 + n].decode("utf-8"))
    rest = 20 + n
    blob = b""
    if rest + 8 <= length:
        m, kind2 = struct.unpack_from("<I4s", data, rest)
        if kind2 == b"BIN\0":
            blob = data[rest + 8:rest + 8 + m]
    return doc, blob


def accessor_array(doc: dict[str, Any], blob: bytes, index: int) -> npt.NDArray[Any]:
    """An accessor's data as a numpy array ``(count, width)`` (sparse ones applied)."""
    acc = doc["accessors"][index]
    dtype = {code: dt for code, dt in _COMPONENTS.values()}[acc["componentType"]]
    width = _WIDTH[acc["type"]]
    count = acc["count"]
    if "bufferView" in acc:
        view = doc["bufferViews"][acc["bufferView"]]
        start = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
        out = np.frombuffer(blob, dtype=dtype, count=count * width, offset=start).reshape(count, width).copy()
    else:
        out = np.zeros((count, width), dtype=dtype)
    sparse = acc.get("sparse")
    if sparse:
        iv, vv = sparse["indices"], sparse["values"]
        idt = {code: dt for code, dt in _COMPONENTS.values()}[iv["componentType"]]
        iview, vview = doc["bufferViews"][iv["bufferView"]], doc["bufferViews"][vv["bufferView"]]
        idx = np.frombuffer(blob, dtype=idt, count=sparse["count"],
                            offset=iview.get("byteOffset", 0) + iv.get("byteOffset", 0))
        vals = np.frombuffer(blob, dtype=dtype, count=sparse["count"] * width,
                             offset=vview.get("byteOffset", 0) + vv.get("byteOffset", 0))
        out[idx.astype(np.int64)] = vals.reshape(-1, width)
    return out


__all__ = ["ARRAY_BUFFER", "ELEMENT_ARRAY_BUFFER", "GlbBuilder", "accessor_array", "read_glb"]
