# SPDX-License-Identifier: MIT
"""The fpo-tiles sampler over numpy arrays.

A :class:`Sampler` holds a sample table (the flat float32 array specified in
``lib/include/fpo/sample.h``) and computes sample ``index`` of pixel
``(px, py)`` in dimension ``dim``, broadcasting over numpy arrays. The loop is
the header's own functions compiled into the extension, so the samples equal
the C library's ``fpo_sampler`` and any port of the header bit for bit. Any
index is a valid input: an index >= spp is folded into [0, spp) as the
header's permutation specifies (the same bits as every other port).
"""
from __future__ import annotations

import os
from typing import Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

from . import _args, _core
from ._errors import InvalidArgumentError



class _RenamedKeys(dict):
    """A dict whose renamed keys still read by their old names ("k",
    "seeds"), with a DeprecationWarning naming the new one."""

    _OLD = {"k": "subset_count", "seeds": "seed_count"}

    def __getitem__(self, key: object) -> object:
        if isinstance(key, str) and key in self._OLD and not super().__contains__(key):
            _args.warn_renamed(f"the key {key!r}", f"{self._OLD[key]!r}")
            key = self._OLD[key]
        return super().__getitem__(key)


#: The runtime's sampler defaults (``fpo_sampler_options_init()``):
#: subset_count, seed_count, seed, method (None: the default method for the
#: strata setting), missing, strata; and the names accepted for missing and
#: strata. (The old keys "k" and "seeds" still read, deprecated.)
SAMPLER_DEFAULTS: dict = _RenamedKeys(_core.sampler_defaults())

#: The newest table format version this build reads (``FPO_SAMPLE_TABLE_VERSION``;
#: it reads 1 to 4: 2 a table with strata entries, 3 one with XOR entries, 4
#: one with screen-key entries).
TABLE_VERSION = 4

#: The pixel (film position) dimension (``FPO_SAMPLE_PIXEL_DIM``): the one
#: that ``strata="pixel"`` stratifies.
PIXEL_DIM = 0xFFFFFFFF

#: Entry flags (``FPO_SAMPLE_FLAG_*``).
FLAG_PREFIX, FLAG_SUBSETS, FLAG_NESTED, FLAG_STRATA_PIXEL, FLAG_STRATA_ALL = 1, 2, 4, 8, 16
#: With FLAG_STRATA_PIXEL or _ALL: the strata shift XORs the stratum indices
#: (base-2 net sets, spp a power of two) instead of adding them mod spp.
FLAG_STRATA_XOR = 32
#: Screen-space keys: the entry's sets are followed by an optimised key tile
#: (sample.h, "Screen-space keys"); with FLAG_SCREEN_XOR its moves are digital.
FLAG_SCREEN, FLAG_SCREEN_XOR = 64, 128

_CHECK_RULES = {
    1: "shorter than its header and one entry",
    2: "t[0] is not 1, 2, 3 or 4, is 1 in a table with strata entries, below 3 in one with XOR entries, "
       "or below 4 in one with screen entries",
    3: "t[1] is not the number of words (or the table has 2^24 words or more)",
    4: "the entry count or entry size is wrong, or the entries do not fit",
    5: "a field is not a non-negative integer below 2^24, spp, n or S is 0, or spp or S is above 65536",
    6: "spp not strictly ascending, or n < spp", 7: "t[b+4] is not 1.0f / spp",
    8: "a set's points reach outside the table or into its header",
    9: "a point coordinate is outside [0, 1)",
    10: "a strata entry has both strata flags, n != spp, or its stratum bounds do not fit or are not exact; "
        "or an XOR entry has no strata flag or an spp that is not a power of two",
    11: "a screen entry has another flag, lacks FLAG_SCREEN, has n != spp, or its key tile does not fit, "
        "has a side that is not a power of two in [4, 256] or a record outside its sets or 24-bit offsets",
}

ArrayLikeU32 = Union[int, npt.ArrayLike]


def check_table(table: npt.ArrayLike) -> npt.NDArray[np.float32]:
    """Validates a sample table (``fpo_sample_table_check()``) and returns it
    as a read-only C-contiguous float32 array (a view when it already is one).

    Raises:
        InvalidArgumentError: the table breaks a rule of sample.h (the message
            names the rule).
    """
    array = np.asarray(table)
    if array.dtype.kind not in "fiu":
        raise TypeError(f"a sample table holds float32 words, not {array.dtype}")
    array = np.ascontiguousarray(array, dtype=np.float32).reshape(-1)
    rule = _core.sample_table_check(array)
    if rule != 0:
        raise InvalidArgumentError(2, f"not a valid sample table: rule {rule}: {_CHECK_RULES.get(rule, '?')}")
    view = array.view()
    view.flags.writeable = False
    return view


def read_table(path: Union[str, "os.PathLike[str]"]) -> npt.NDArray[np.float32]:
    """Reads a table file (``fpo export --format table``: little-endian
    float32 words) and checks it."""
    return check_table(np.fromfile(_args.path("table", path), dtype="<f4"))


def table_entries(table: npt.NDArray[np.float32]) -> list:
    """The entries of a checked table as dicts (spp, n, sets, offset, inv_spp,
    flags, and bounds: where a strata entry's stratum bounds start)."""
    count = int(table[2])
    rows = []
    for e in range(count):
        b = 4 + 6 * e
        rows.append(dict(spp=int(table[b]), n=int(table[b + 1]), sets=int(table[b + 2]),
                         offset=int(table[b + 3]), inv_spp=float(table[b + 4]), flags=int(table[b + 5]),
                         bounds=int(table[b + 3]) + 2 * int(table[b + 1]) * int(table[b + 2])))
    return rows


def _flat_u32(name: str, value: ArrayLikeU32, shape: Tuple[int, ...]) -> np.ndarray:
    """value as a flat uint32 array of the broadcast shape's size, or of
    length 1 when it is one value (the C loop broadcasts it by a zero stride).
    A C-contiguous uint32 array of the full shape is passed without copy."""
    array = np.asarray(value)
    if array.dtype != np.uint32:
        if array.dtype.kind not in "iub":
            raise TypeError(f"{name} must hold integers, not {array.dtype}")
        if array.size and (array.min() < 0 or array.max() > 0xFFFFFFFF):
            raise InvalidArgumentError(2, f"{name} must lie in 0 .. 2^32 - 1")
        array = array.astype(np.uint32)
    if array.size == 1:
        return array.reshape(1)
    return np.ascontiguousarray(np.broadcast_to(array, shape)).reshape(-1)


class Sampler:
    """The fpo-tiles sampler for one spp, over a sample table.

    Args:
        table: a sample table (float32 array as specified in sample.h), e.g.
            from :func:`read_table` or :meth:`Store.sample_table`, or a table
            file's path. The sampler keeps its own read-only copy, so later
            changes to the array cannot reach it.
        spp: samples per pixel (an int); the table must have an entry for it.
        seed: the sampler seed (an int in 0 .. 2^32 - 1; None: the runtime's
            default), mixed into every pixel's key.

    ``sample_2d`` / ``sample_1d`` broadcast their four arguments against each
    other like numpy ufuncs: ``sampler.sample_2d(px[:, None], py, j, 0)``.
    """

    def __init__(self, table: npt.ArrayLike, spp: int, seed: Optional[int] = None, *,
                 info: Optional[dict] = None) -> None:
        if isinstance(table, (str, bytes, os.PathLike)):
            table = read_table(table)
        spp = _args.uint32("spp", spp, 1)
        seed = SAMPLER_DEFAULTS["seed"] if seed is None else _args.uint32("seed", seed)
        self._setup(check_table(np.array(table, dtype=np.float32, copy=True)), spp, seed, info)

    @classmethod
    def _trusted(cls, table: np.ndarray, spp: int, seed: int, info: Optional[dict]) -> "Sampler":
        """A sampler over a table that nobody else holds (a fresh copy from the
        runtime): no second copy."""
        self = cls.__new__(cls)
        self._setup(check_table(table), spp, seed, info)
        return self

    def _setup(self, table: np.ndarray, spp: int, seed: int, info: Optional[dict]) -> None:
        self.table = table
        #: What the library's sampler reported (Store.sampler), else None:
        #: spp, n, subset_count, sets, seed, flags.
        self.info = info
        #: The spp served (with missing="round-up" the stored n that served a missing spp).
        self.spp = spp
        self.seed = seed
        self.entry = _core.sample_find(self.table, self.spp)
        if self.entry < 0:
            have = [e["spp"] for e in table_entries(self.table)]
            raise InvalidArgumentError(2, f"the table has no entry for spp = {spp} (it has {have})")
        self._row = table_entries(self.table)[self.entry]

    @property
    def flags(self) -> int:
        """The entry's FPO_SAMPLE_FLAG_* bits (1: prefix of a larger set, 2: subsets,
        4: that prefix in a stored nested order, 8: strata on the pixel dimension,
        16: strata on every 2D dimension, 32: with 8 or 16, the XOR shift of net sets,
        64: screen-space keys, 128: with 64, their digital move)."""
        return self._row["flags"]

    @property
    def sets(self) -> int:
        """The number of stored sets the dimensions choose from (S)."""
        return self._row["sets"]

    @property
    def n(self) -> int:
        """Points per set served (spp, or more for a prefix entry)."""
        return self._row["n"]

    def _inputs(self, px: ArrayLikeU32, py: ArrayLikeU32, index: ArrayLikeU32, dim: ArrayLikeU32):
        shape = np.broadcast_shapes(np.shape(px), np.shape(py), np.shape(index), np.shape(dim))
        return shape, [_flat_u32(n, v, shape) for n, v in
                       (("px", px), ("py", py), ("index", index), ("dim", dim))]

    def sample_2d(self, px: ArrayLikeU32, py: ArrayLikeU32, index: ArrayLikeU32,
                  dim: ArrayLikeU32, frame: int = 0) -> npt.NDArray[np.float32]:
        """2D sample ``index`` of pixel (px, py) in dimension ``dim``
        (``PIXEL_DIM`` for the film position; with strata the samples of a
        stratified dimension are n-rooks per pixel). The samples of a pixel's
        pattern are indices 0 .. spp - 1; a larger index is folded into them.
        ``frame`` (an int, 0 .. 2^32 - 1) changes the samples of a screen-key
        entry (``fpo_sample_2d_frame``); other entries do not read it.

        Returns:
            float32 array of the broadcast shape + (2,), each coordinate in [0, 1).

        Raises:
            InvalidArgumentError: a value outside uint32.
        """
        shape, flat = self._inputs(px, py, index, dim)
        out = np.empty((int(np.prod(shape, dtype=np.int64)), 2), dtype=np.float32)
        _core.sample_2d(self.table, self.entry, *flat, self.seed, out, _args.uint32("frame", frame))
        return out.reshape(shape + (2,))

    def sample_1d(self, px: ArrayLikeU32, py: ArrayLikeU32, index: ArrayLikeU32,
                  dim: ArrayLikeU32, frame: int = 0) -> npt.NDArray[np.float32]:
        """1D sample ``index`` of pixel (px, py) in dimension ``dim``:
        the spp samples of a pixel fall one per stratum [k/spp, (k+1)/spp),
        shifted together (sample.h); of a screen-key entry, the x of the 2D
        sample. float32 array of the broadcast shape."""
        shape, flat = self._inputs(px, py, index, dim)
        out = np.empty(int(np.prod(shape, dtype=np.int64)), dtype=np.float32)
        _core.sample_1d(self.table, self.entry, *flat, self.seed, out, _args.uint32("frame", frame))
        return out.reshape(shape)

    def __repr__(self) -> str:
        return f"fpotiles.Sampler(spp={self.spp}, seed={self.seed}, table words={self.table.size})"
