"""A small writer of NetCDF classic files (CDF-1, the format every NetCDF library reads),
numpy only: fixed dimensions, float or double variables, text and number attributes."""

import struct

import numpy as np

_DIM, _VAR, _ATT = 10, 11, 12
_TYPES = {np.dtype(">i4"): 4, np.dtype(">f4"): 5, np.dtype(">f8"): 6}


def _pad(b):
    return b + b"\0" * (-len(b) % 4)


def _name(s):
    b = s.encode()
    return struct.pack(">i", len(b)) + _pad(b)


def _attrs(attrs):
    if not attrs:
        return struct.pack(">ii", 0, 0)
    out = struct.pack(">ii", _ATT, len(attrs))
    for k, v in attrs.items():
        if isinstance(v, str):
            b = v.encode()
            out += _name(k) + struct.pack(">ii", 2, len(b)) + _pad(b)
        else:
            a = np.atleast_1d(np.asarray(v, dtype=">f8"))
            out += _name(k) + struct.pack(">ii", 6, a.size) + a.tobytes()
    return out


def write(path, dims, variables, attrs=None):
    """Write `path`: dims an ordered dict {name: length}; variables a list of
    (name, (dim names...), array, {attribute: value}) whose arrays are float32 or float64
    (written big-endian as NetCDF stores them); attrs the global attributes."""
    names = list(dims)
    body, vars_ = [], []
    for name, vdims, data, vattrs in variables:
        data = np.asarray(data)
        dtype = np.dtype(">f4") if data.dtype == np.float32 else np.dtype(">f8")
        shape = tuple(dims[d] for d in vdims)
        if data.shape != shape:
            raise ValueError(f"netcdf {path}: variable {name} has shape {data.shape}, its "
                             f"dimensions {vdims} say {shape}")
        raw = _pad(np.ascontiguousarray(data, dtype=dtype).tobytes())
        vars_.append((name, [names.index(d) for d in vdims], vattrs, _TYPES[dtype], raw))
    head = b"CDF\x01" + struct.pack(">i", 0)
    head += struct.pack(">ii", _DIM, len(names)) + b"".join(
        _name(d) + struct.pack(">i", dims[d]) for d in names)
    head += _attrs(attrs or {})

    def var_list(offsets):
        out = struct.pack(">ii", _VAR, len(vars_))
        for (name, ids, vattrs, t, raw), begin in zip(vars_, offsets):
            out += _name(name) + struct.pack(">i", len(ids)) + b"".join(
                struct.pack(">i", i) for i in ids)
            out += _attrs(vattrs) + struct.pack(">iii", t, len(raw), begin)
        return out

    size = len(head) + len(var_list([0] * len(vars_)))
    offsets, at = [], size
    for v in vars_:
        offsets.append(at)
        at += len(v[4])
    if at >= 2**31:
        raise ValueError(f"netcdf {path}: {at} bytes do not fit a classic (CDF-1) file")
    with open(path, "wb") as f:
        f.write(head + var_list(offsets))
        for v in vars_:
            f.write(v[4])
