# SPDX-License-Identifier: MIT
"""The fpo-tiles sampler as a Mitsuba 3 sampler plugin ``fpo``.

    import mitsuba as mi
    mi.set_variant("llvm_ad_rgb")           # or scalar_rgb, or another variant
    import fpotiles.mitsuba
    fpotiles.mitsuba.register()             # for the variant set now
    scene = mi.load_dict({..., "sampler": {"type": "fpo", "sample_count": 16}})

Properties (each checked when the plugin is created: a bad value, a store
that does not open or cannot serve the spp raises there, not at render):
    store (str): an fpo-tiles store; or ``table`` (str): a table file written
        by ``fpo export --format table``. Neither: the default store
        (:func:`fpotiles.default_store_path`).
    sample_count (int, default 4): spp requested. With a store and
        ``missing_spp`` "round-up" a spp the store lacks is served by the
        smallest stored n above, and ``sample_count()`` reports that n (as
        Mitsuba's own samplers round their counts).
    subset_count, method, strata, missing_spp (with a store; default: the
        runtime's, :data:`fpotiles.SAMPLER_DEFAULTS`): as for ``Store.sampler``
        (subset_count >= 2: subsets of partitioned sets; ``k``, its old name,
        still works with a DeprecationWarning; strata "none", "pixel", "all";
        missing_spp "round-up", "prefix", "fail"). With a table file its
        entry flags decide.
    seed (int, default: the runtime's, 0): the sampler seed, added (mod 2^32)
        to the seed that ``mi.render(seed=...)`` passes.
    samples_per_pass (int): the samples per pixel and pass to assume before
        an integrator says (``set_samples_per_wavefront``); the integrator's
        value always wins, so rendering in passes (the integrator's
        ``samples_per_pass``) gives the same samples as one pass.
    width (int, default 0): the film width in pixels. With it, lane pixel p is
        pixel (p mod width, p div width) of the C sampler (relative to the
        crop window); without it, pixel (p, 0).
    screen (str, default "none"; with a store): "keys" serves the store's
        screen-space keys (``fpo screen-keys``): each pixel reads its set and
        offset from a stored tile of keys, so that neighbouring pixels'
        errors cancel (docs/internals/screen-space.md). With a table file
        its entry flags decide.
    frame (int, default 0): the frame index of a screen entry's samples
        (``fpo_sample_2d_frame``). The seed (``seed`` plus the render seed)
        chooses where the pixels read the key tile and the per-tile moves;
        the frame re-draws only the per-tile moves. Accumulating frames
        0, 1, ... under one seed keeps the key tile's pairing of neighbours
        in every frame; re-seeding each frame instead redraws everything.
        Entries without screen keys ignore it (vary the seed there).
        ``set_frame(f)`` changes it for this sampler and its copies (no
        new kernel: the frame is an opaque value).

What each call returns. JIT variants (``llvm_*``, ``cuda_*``) run one
wavefront: lane l of ``seed(s, W)`` is pixel p = l div P and sample
j = pass * P + (l mod P), P the samples per wavefront that the integrator set
(``set_samples_per_wavefront``, 1 by default as for every Mitsuba sampler),
pass the number of ``advance()`` calls since ``seed``. Scalar variants seed
once per pixel with Mitsuba's per-pixel seed value q: pixel (q, 0), and
sample j counts the ``advance()`` calls since that seed (an integrator's
passes seed each pixel once per pass, so there each pass is a pattern of its
own). The d-th
``next_1d``/``next_2d`` call since the last ``seed``/``advance`` is dimension
d (1D and 2D calls share the counter). With a strata entry the counter starts
at the pixel dimension 0xffffffff instead of 0: the first call, Mitsuba's
film position, is PixelSampler's ``get_pixel_2d()`` and the d-th call after it
is dimension d - 1. Each call returns exactly ``fpo_sample_2d_frame`` /
``fpo_sample_1d_frame`` of sample.h for (table entry of spp, px, py, j, d,
seed, frame); a screen entry's 1D sample is the x of its 2D sample,
computed in JIT variants by Dr.Jit array operations (the header's formulas
from the constants below, which a test compares with the header) and in
scalar variants by the compiled header.
"""
from __future__ import annotations

import ctypes
import types
import warnings
from typing import Any, Dict, Optional, Tuple

from . import _args
from .sampler import (FLAG_STRATA_ALL, FLAG_STRATA_PIXEL, FLAG_STRATA_XOR, PIXEL_DIM, SAMPLER_DEFAULTS,
                      Sampler as _NumpySampler, read_table, table_entries)

# ---- sample.h's constants, as data (tests/python/test_sample_spec.py parses
# the header and compares) -----------------------------------------------------

_GOLDEN = 0x9E3779B9
#: pixel_key and dim_key add (px, py, dim) + multiple * GOLDEN.
_KEY_MULTIPLES = (2, 3, 4)
_SALT_U = 0x68E31DA4
_SALT_V = 0xB5297A4D
_BELOW_ONE = 1.0 - 2.0 ** -24
_M32 = 0xFFFFFFFF

#: mix(x), step by step: ("xorshr", s) is x ^= x >> s; ("mul", c) is x *= c.
_MIX_STEPS = (("xorshr", 17), ("mul", 0xED5AD4BB), ("xorshr", 11), ("mul", 0xAC4C1B51),
              ("xorshr", 15), ("mul", 0x31848BAB), ("xorshr", 14))

#: One round of permute on i with key p and mask m: ("xorkey", s) is
#: i ^= p >> s; ("mul", c) is i *= c; ("mulodd", s) is i *= 1 | (p >> s);
#: ("xormasked", s) is i ^= (i & m) >> s; ("and",) is i &= m; ("xorshr", s)
#: is i ^= i >> s.
_PERMUTE_ROUND = (("xorkey", 0), ("mul", 0xE170893D), ("xorkey", 16), ("xormasked", 4), ("xorkey", 8),
                  ("mul", 0x0929EB3F), ("xorkey", 23), ("xormasked", 1), ("mulodd", 27), ("mul", 0x6935FA69),
                  ("xormasked", 11), ("mul", 0x74DCB303), ("xormasked", 2), ("mul", 0x9E501CC3),
                  ("xormasked", 2), ("mul", 0xC860A3DF), ("and",), ("xorshr", 5))

#: permute's rotation r = ((p >> 16) * l) >> 16.
_ROTATION_SHIFT = 16
#: The set: s = ((((a & 0xff) << 8) | (b & 0xff)) * S) >> 16.
_SET_BITS = 8
#: A hash word's 24 high bits as a float in [0, 1): (w >> 8) * 2^-24.
_UNIT_SHIFT = 8

#: Screen entries: FPO_SAMPLE_FLAG_SCREEN and _SCREEN_XOR; the salts of the
#: look-up key LK and the tile key (FPO_SAMPLE_SALT_LOOK, _TILE); the frame
#: key adds frame + 5 GOLDEN; a key record's words (set, OX, OY); the
#: look-up offset's bytes (x: bits 0-7, y: bits 16-23 of dim_key(LK, dim));
#: coordinates move as 24-bit fixed point.
_FLAG_SCREEN, _FLAG_SCREEN_XOR = 64, 128
_SALT_LOOK = 0x2545F491
_SALT_TILE = 0x5CEE5CEE
_FRAME_MULTIPLE = 5
_RECORD_WORDS = 3
_LOOK_Y_SHIFT = 16
_FIXED_BITS = 24


def _dr_mix(x):
    for op, v in _MIX_STEPS:
        x = x ^ (x >> v) if op == "xorshr" else x * v
    return x


def _dr_pixel_key(seed_key, px, py):
    """pixel_key_seeded(seed_key, px, py) = mix(mix(k ^ (px + 2G)) ^ (py + 3G))."""
    g = [(m * _GOLDEN) & _M32 for m in _KEY_MULTIPLES]
    return _dr_mix(_dr_mix(seed_key ^ (px + g[0])) ^ (py + g[1]))


def _dr_dim_key(key, dim):
    """dim_key(key, dim) = mix(key ^ (dim + 4G))."""
    return _dr_mix(key ^ (dim + ((_KEY_MULTIPLES[2] * _GOLDEN) & _M32)))


def _dr_round(i, p, m: int):
    for step in _PERMUTE_ROUND:
        op = step[0]
        if op == "xorkey":
            i = i ^ (p >> step[1])
        elif op == "mul":
            i = i * step[1]
        elif op == "mulodd":
            i = i * (1 | (p >> step[1]))
        elif op == "xormasked":
            i = i ^ ((i & m) >> step[1])
        elif op == "and":
            i = i & m
        else:
            i = i ^ (i >> step[1])
    return i


def _permute_mask(l: int) -> int:
    m = l - 1
    for s in (1, 2, 4, 8, 16):
        m |= m >> s
    return m


def _dr_permute(dr, UInt32, i, l: int, p):
    """sample.h's permute(i, l, p) on Dr.Jit arrays: the index folded into
    [0, l), then the cycle walk as a symbolic while loop (no loop when l is a
    power of two: one round lands below l), then the rotation."""
    m = _permute_mask(l)
    i = UInt32(i) & m
    i = dr.select(i >= l, i - l, i)
    i = _dr_round(i, p, m)
    if l & (l - 1):
        i = dr.while_loop(state=(i,), cond=lambda i: i >= l, body=lambda i: (_dr_round(i, p, m),),
                          labels=("i",), label="fpo_permute")[0]
    i = i + (((p >> _ROTATION_SHIFT) * l) >> _ROTATION_SHIFT)
    return dr.select(i >= l, i - l, i)


# ---- the plugin's properties and tables ---------------------------------------


class _Options:
    """The plugin's properties, checked (Mitsuba's Properties lives only as
    long as the constructor call, so nothing of it is kept)."""

    def __init__(self, props: Any) -> None:
        store, table = props.get("store", ""), props.get("table", "")
        if store and table:
            raise ValueError("fpo sampler: give at most one of the properties 'store' and 'table'")
        self.table = _args.path("table", table) if table else None
        self.store = _args.path("store", store) if store else None
        self.spp = _prop_uint32(props, "sample_count", 4, low=1)
        self.seed = _prop_uint32(props, "seed", SAMPLER_DEFAULTS["seed"])
        self.width = _prop_uint32(props, "width", 0)
        self.per_pass = _prop_uint32(props, "samples_per_pass", 0)
        self.frame = _prop_uint32(props, "frame", 0)
        self.sampler = dict(subset_count=_prop_subset_count(props), method=_prop_text(props, "method"),
                            strata=_prop_text(props, "strata"), missing=_prop_text(props, "missing_spp"))
        screen = _prop_text(props, "screen")
        if screen not in (None, "none", "keys"):
            raise ValueError(f"fpo sampler: property screen: {screen!r} is not 'none' or 'keys'")
        if screen == "keys":  # "none" is the runtime's default: not passed, as before the option existed
            self.sampler["screen"] = screen
        if self.table is not None and any(v is not None for v in self.sampler.values()):
            raise ValueError("fpo sampler: subset_count, method, strata, missing_spp and screen need a "
                             "'store', not a 'table' file")


def _prop_subset_count(props: Any) -> Optional[int]:
    """The property subset_count; `k`, its old name, still works for one release with a DeprecationWarning."""
    if "k" in props:
        if "subset_count" in props:
            raise ValueError("fpo sampler: give subset_count only ('k' is its deprecated name)")
        warnings.warn("fpo sampler: the property 'k' is deprecated, use 'subset_count'", DeprecationWarning,
                      stacklevel=3)
        return _prop_uint32(props, "k", None)
    return _prop_uint32(props, "subset_count", None)


def _prop_uint32(props: Any, name: str, default: Optional[int], low: int = 0) -> Optional[int]:
    if name not in props:
        return default
    try:
        return _args.uint32(name, props.get(name), low)
    except (TypeError, ValueError) as e:
        raise ValueError(f"fpo sampler: property {name}: {e}") from None


def _prop_text(props: Any, name: str) -> Optional[str]:
    value = props.get(name, "") if name in props else ""
    return _args.text(name, str(value)) if value != "" else None


class _Tables:
    """The numpy sampler (its table and entry) for each spp served, built
    from the store or table file; kept outside the sampler's attributes so
    that Dr.Jit never treats them as loop state."""

    def __init__(self, options: _Options) -> None:
        self.options = options
        self.by_spp: Dict[int, _NumpySampler] = {}  # requested spp -> sampler
        self.jit: Dict[int, Any] = {}  # served spp -> the table as a Dr.Jit Float array

    def sampler(self, spp: int) -> _NumpySampler:
        """The sampler serving ``spp`` (its .spp may be larger: round-up)."""
        if spp not in self.by_spp:
            self.by_spp[spp] = self._build(spp)
        return self.by_spp[spp]

    def _build(self, spp: int) -> _NumpySampler:
        from . import Store
        if self.options.table is not None:
            return _NumpySampler(read_table(self.options.table), spp)
        with Store(self.options.store) as store:
            return store.sampler(spp, **self.options.sampler)  # a table serves every seed

    def jit_table(self, Float, sampler: _NumpySampler):
        if sampler.spp not in self.jit:
            self.jit[sampler.spp] = Float(sampler.table)
        return self.jit[sampler.spp]


# ---- reading the integrator's samples per wavefront ---------------------------

# Mitsuba keeps the count that set_samples_per_wavefront() sets in the C++
# object, with no getter and no virtual call a Python sampler could see. Its
# word is found once per variant by setting distinct values on a probe
# sampler, and read from there; where it cannot be found, a render in
# several passes is refused.
_PROBE_COUNT = 720720  # divisible by every probe value
_PROBE_VALUES = (7, 11, 13, 16)
_PROBE_WORDS = 64


def _find_per_wavefront_word(mi) -> Optional[int]:
    probe = mi.load_dict({"type": "independent", "sample_count": _PROBE_COUNT})
    found = None
    for v in _PROBE_VALUES:
        probe.set_samples_per_wavefront(v)
        words = (ctypes.c_uint32 * _PROBE_WORDS).from_address(probe.ptr)
        hits = {w for w in range(1, _PROBE_WORDS) if words[w] == v and words[w - 1] == _PROBE_COUNT}
        found = hits if found is None else found & hits
    return next(iter(found)) if found and len(found) == 1 else None


def _per_wavefront(sampler: Any, word: Optional[int]) -> Optional[int]:
    if word is None:
        return None
    return int(ctypes.c_uint32.from_address(sampler.ptr + 4 * word).value)


# ---- the plugin ---------------------------------------------------------------


class _FpoSampler:
    """fpo-tiles sampler (see fpotiles.mitsuba). ``register`` makes a subclass
    of the variant's ``mi.Sampler`` with these methods; ``_v`` holds that
    variant's types."""

    _v: Any = None

    def __init__(self, props: Any, tables: Optional[_Tables] = None) -> None:
        if tables is None:
            tables = _Tables(_Options(props))
        served = tables.sampler(tables.options.spp)  # opens the store, builds the sampler: errors here
        props["sample_count"] = served.spp
        self._v.Sampler.__init__(self, props)
        if tables.options.per_pass:
            self._v.Sampler.set_samples_per_wavefront(self, tables.options.per_pass)
        self.tables = tables
        self._use(served)
        # Per-lane state (loop state in traced loops): the pixel key, the
        # sample index and the dimension counter; for a screen entry also the
        # pixel and the seed's look-up and frame keys.
        self.key, self.index, self.dim = self._v.UInt32(0), self._v.UInt32(0), self._v.UInt32(0)
        self.lane_px, self.lane_py = self._v.UInt32(0), self._v.UInt32(0)
        self.look_key, self.frame_key = self._v.UInt32(0), self._v.UInt32(0)
        self.per_pass = 1

    def _use(self, sampler: _NumpySampler) -> None:
        self.numpy_sampler = sampler
        row = dict(table_entries(sampler.table)[sampler.entry])
        if row["flags"] & _FLAG_SCREEN:  # the key tile's side T = t[K] (K: the entry's "bounds" word)
            row["tile"] = int(sampler.table[row["bounds"]])
            row["tile_log"] = row["tile"].bit_length() - 1
        self.row = row
        # With strata the first call (the film position) is the pixel dimension.
        self.dim0 = PIXEL_DIM if self.row["flags"] & (FLAG_STRATA_PIXEL | FLAG_STRATA_ALL) else 0

    def set_frame(self, frame: int) -> None:
        """The frame index from the next ``seed`` on, for this sampler and its
        copies (fork, clone): the one a render makes of it too."""
        self.tables.options.frame = _args.uint32("frame", frame)

    def set_sample_count(self, spp: int) -> None:
        served = self.tables.sampler(_args.uint32("sample_count", spp, 1))
        self._v.Sampler.set_sample_count(self, served.spp)
        self._use(served)

    # -- seeding ------------------------------------------------------------

    def seed(self, seed, wavefront_size: int = _M32) -> None:
        if self._v.jit:
            self._seed_lanes(seed, 1 if wavefront_size == _M32 else int(wavefront_size))
        else:
            self.px = int(seed) & _M32
            self.index = 0
            self.dim = self.dim0

    def _seed_lanes(self, seed, lanes: int) -> None:
        dr, UInt32 = self._v.dr, self._v.UInt32
        self.per_pass = self._passes_check()
        lane = dr.arange(UInt32, lanes)
        pixel = lane // self.per_pass
        width = self.tables.options.width
        px, py = (pixel % width, pixel // width) if width > 0 else (pixel, dr.zeros(UInt32, lanes))
        s = UInt32(seed) + self.tables.options.seed
        dr.make_opaque(s)  # so that another seed reuses the compiled kernel
        seed_key = _dr_mix(s + _GOLDEN)
        self.key = _dr_pixel_key(seed_key, px, py)
        self.index = lane % self.per_pass
        self.dim = dr.full(UInt32, self.dim0, lanes)
        if self.row["flags"] & _FLAG_SCREEN:
            self._seed_screen(seed_key, px, py)

    def _seed_screen(self, seed_key, px, py) -> None:
        """A screen entry's per-seed keys: LK (where pixels read the key tile)
        and FK (the tiles' moves g, per seed and frame)."""
        frame = self._v.UInt32(self.tables.options.frame)
        self._v.dr.make_opaque(frame)  # another frame reuses the compiled kernel
        self.lane_px, self.lane_py = px, py
        self.look_key = _dr_mix(seed_key ^ _SALT_LOOK)
        self.frame_key = _dr_mix(_dr_mix(seed_key ^ _SALT_TILE) ^ (frame + ((_FRAME_MULTIPLE * _GOLDEN) & _M32)))

    def _passes_check(self) -> int:
        """The integrator's samples per wavefront (1 unless it set one)."""
        spp = self.numpy_sampler.spp
        per_pass = _per_wavefront(self, self._v.per_wavefront_word)
        if not per_pass or spp % per_pass:
            raise ValueError(f"fpo sampler: sample_count {spp} is not a multiple of the samples per pass "
                             f"({per_pass})")
        return per_pass

    def advance(self) -> None:
        # No super() call: in Mitsuba 3.9 it would run this override again.
        if self._v.jit:
            self.index = self.index + self.per_pass
            self.dim = self._v.dr.full(self._v.UInt32, self.dim0, self._v.dr.width(self.index))
        else:
            self.index += 1
            self.dim = self.dim0

    def schedule_state(self) -> None:
        if self._v.jit:
            self._v.dr.schedule(self.key, self.index, self.dim, self.lane_px, self.lane_py, self.look_key,
                                self.frame_key)

    # -- samples ------------------------------------------------------------

    def next_1d(self, active=True):
        if not self._v.jit:
            return self._scalar_call(_scalar_1d)
        if self.row["flags"] & _FLAG_SCREEN:
            return self._jit_screen()[0]
        dr = self._v.dr
        h, j = self._jit_key()
        x = (self._v.Float(j) + self._jit_unit(_dr_mix(h ^ _SALT_U))) * self.row["inv_spp"]
        return dr.minimum(x, _BELOW_ONE)

    def next_2d(self, active=True):
        if not self._v.jit:
            x, y = self._scalar_call(_scalar_2d)
            return self._v.Point2f(x, y)
        if self.row["flags"] & _FLAG_SCREEN:
            return self._v.Point2f(*self._jit_screen())
        dim = self.dim
        h, j = self._jit_key()
        a, b = _dr_mix(h ^ _SALT_U), _dr_mix(h ^ _SALT_V)
        x0, y0 = self._jit_point(a, b, j)
        x, y = self._jit_wrap(x0 + self._jit_unit(a)), self._jit_wrap(y0 + self._jit_unit(b))
        flags = self.row["flags"]
        if flags & (FLAG_STRATA_PIXEL | FLAG_STRATA_ALL):
            xs, ys = self._jit_strata(x0, a), self._jit_strata(y0, b)
            if flags & FLAG_STRATA_ALL:
                x, y = xs, ys
            else:
                pixel = dim == PIXEL_DIM
                x, y = self._v.dr.select(pixel, xs, x), self._v.dr.select(pixel, ys, y)
        return self._v.Point2f(x, y)

    def _jit_key(self):
        h = _dr_dim_key(self.key, self.dim)
        self.dim = self.dim + 1
        return h, _dr_permute(self._v.dr, self._v.UInt32, self.index, self.row["spp"], h)

    def _jit_unit(self, word):
        return self._v.Float(word >> _UNIT_SHIFT) * (2.0 ** -24)

    def _jit_wrap(self, z):
        dr = self._v.dr
        return dr.minimum(dr.select(z >= 1, z - 1, z), _BELOW_ONE)

    def _jit_point(self, a, b, j) -> Tuple[Any, Any]:
        """Point j of the set that a and b choose."""
        row, mask = self.row, (1 << _SET_BITS) - 1
        s = ((((a & mask) << _SET_BITS) | (b & mask)) * row["sets"]) >> (2 * _SET_BITS)
        at = row["offset"] + 2 * (s * row["n"] + j)
        table = self._table()
        return self._v.dr.gather(self._v.Float, table, at), self._v.dr.gather(self._v.Float, table, at + 1)

    def _table(self):
        return self.tables.jit_table(self._v.Float, self.numpy_sampler)

    def _jit_strata(self, z0, word):
        """sample.h's fpo_sample_strata_shift on Dr.Jit arrays: the stratum
        moves by XOR with col(u) for an XOR entry (fpo_sample_strata_move),
        else by addition mod l."""
        dr, Float, UInt32 = self._v.dr, self._v.Float, self._v.UInt32
        row = self.row
        l = row["spp"]

        def col(q):
            return (((q >> 12) * l) + (((q & 0xFFF) * l) >> 12)) >> 12

        u = word >> _UNIT_SHIFT
        z = UInt32(z0 * 16777216.0)
        if row["flags"] & FLAG_STRATA_XOR:
            k = col(z) ^ col(u)
        else:
            k = col(z) + col(u)
            k = dr.select(k >= l, k - l, k)
        r = ((z * l) + (u * l)) & 0xFFFFFF
        x = (Float(k) + Float(r) * (2.0 ** -24)) * row["inv_spp"]
        lo = dr.gather(Float, self._table(), row["bounds"] + 2 * k)
        hi = dr.gather(Float, self._table(), row["bounds"] + 2 * k + 1)
        return dr.minimum(dr.maximum(x, lo), hi)

    def _jit_screen(self) -> Tuple[Any, Any]:
        """A screen entry's 2D sample (sample.h's fpo_sample_2d_screen_state)
        on Dr.Jit arrays: permute's index from H as for every entry, the key
        record at the pixel moved by look = dim_key(LK, dim) in the T x T
        tile, the tile's move g from GH, and the point moved by the record's
        offset and g in 24-bit fixed point."""
        dr, Float, UInt32 = self._v.dr, self._v.Float, self._v.UInt32
        row, table, dim = self.row, self._table(), self.dim
        _, j = self._jit_key()
        look = _dr_dim_key(self.look_key, dim)
        lx = (self.lane_px + (look & 0xFF)) & (row["tile"] - 1)
        ly = (self.lane_py + ((look >> _LOOK_Y_SHIFT) & 0xFF)) & (row["tile"] - 1)
        record = row["bounds"] + 1 + _RECORD_WORDS * (ly * row["tile"] + lx)
        s, ox, oy = (UInt32(dr.gather(Float, table, record + w)) for w in range(_RECORD_WORDS))
        t = row["tile_log"]
        gh = _dr_dim_key(_dr_pixel_key(self.frame_key, self.lane_px >> t, self.lane_py >> t), dim)
        gx, gy = _dr_mix(gh ^ _SALT_U) >> _UNIT_SHIFT, _dr_mix(gh ^ _SALT_V) >> _UNIT_SHIFT
        at = row["offset"] + 2 * (s * row["n"] + j)
        x0, y0 = dr.gather(Float, table, at), dr.gather(Float, table, at + 1)
        return self._jit_fixed_move(x0, ox, gx), self._jit_fixed_move(y0, oy, gy)

    def _jit_fixed_move(self, z0, offset, g):
        """z0 to 24 bits (exact product, truncating conversion), moved by the
        key's offset and g: XOR for a SCREEN_XOR entry, else addition mod
        2^24; back to float32 (exact)."""
        z = self._v.UInt32(z0 * float(1 << _FIXED_BITS))
        if self.row["flags"] & _FLAG_SCREEN_XOR:
            z = z ^ offset ^ g
        else:
            z = (z + offset + g) & ((1 << _FIXED_BITS) - 1)
        return self._v.Float(z) * (2.0 ** -_FIXED_BITS)

    def _scalar_call(self, call):
        s, o = self.numpy_sampler, self.tables.options
        frame = o.frame if self.row["flags"] & _FLAG_SCREEN else 0  # other entries do not read it
        value = call(s.table, s.entry, self.px, 0, self.index, self.dim, o.seed, frame)
        self.dim = (self.dim + 1) & _M32
        return value

    # -- copies -------------------------------------------------------------

    def _copy(self):
        props = self._v.Properties("fpo")
        props["sample_count"] = self._v.Sampler.sample_count(self)
        copy = type(self)(props, self.tables)
        if self._v.jit:
            self._v.Sampler.set_samples_per_wavefront(copy, _per_wavefront(self, self._v.per_wavefront_word))
        return copy

    def fork(self):
        return self._copy()

    def clone(self):
        """The same sampler in the same state: the same samples from here on."""
        copy = self._copy()
        copy.key, copy.index, copy.dim, copy.per_pass = self.key, self.index, self.dim, self.per_pass
        copy.lane_px, copy.lane_py, copy.look_key, copy.frame_key = (self.lane_px, self.lane_py, self.look_key,
                                                                     self.frame_key)
        copy.px = getattr(self, "px", 0)
        return copy

    def to_string(self) -> str:
        o = self.tables.options
        return (f"FpoSampler[sample_count={self._v.Sampler.sample_count(self)}, seed={o.seed}, "
                f"frame={o.frame}, store={o.store or o.table or '(default)'!r}]")


def _scalar_2d(*args):
    from . import _core
    return _core.sample_2d_one(*args)  # (table, entry, px, py, index, dim, seed, frame)


def _scalar_1d(*args):
    from . import _core
    return _core.sample_1d_one(*args)


def register(name: str = "fpo") -> type:
    """Registers the sampler plugin ``name`` (default ``"fpo"``) for the
    Mitsuba variant that is set now (call ``mi.set_variant`` first; register
    again after switching variants). Returns the sampler class."""
    import drjit as dr
    import mitsuba as mi

    if mi.variant() is None:
        raise RuntimeError("fpotiles.mitsuba.register(): call mitsuba.set_variant() first")
    jit = dr.is_jit_v(mi.Float)
    word = _find_per_wavefront_word(mi) if jit else None
    if jit and word is None:
        raise RuntimeError(f"fpotiles.mitsuba.register(): mitsuba {mi.__version__} keeps the integrator's samples "
                           "per pass where this plugin cannot read them; it needs a Mitsuba 3 release it knows")
    v = types.SimpleNamespace(dr=dr, jit=jit, Sampler=mi.Sampler, UInt32=mi.UInt32, Float=mi.Float,
                              Point2f=mi.Point2f, Properties=mi.Properties, per_wavefront_word=word)
    # nanobind types take one base: the methods are copied onto the subclass.
    methods = {k: f for k, f in vars(_FpoSampler).items() if k not in ("__dict__", "__weakref__")}
    cls = type("FpoSampler", (mi.Sampler,), {**methods, "_v": v})
    mi.register_sampler(name, lambda props: cls(props))
    return cls
