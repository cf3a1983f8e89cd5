# SPDX-License-Identifier: MIT
"""The fpo-tiles sampler as a Mitsuba 3 sampler plugin ``fpo``.

    import mitsuba as mi
    mi.set_variant("llvm_ad_rgb")           # or scalar_rgb, or another variant
    import fpotiles.mitsuba
    fpotiles.mitsuba.register()             # for the variant set now
    scene = mi.load_dict({..., "sampler": {"type": "fpo", "store": "fpo-tiles.sqlite",
                                           "sample_count": 16}})

Properties:
    store (str): an fpo-tiles store; the sample table is built from it for
        each spp rendered (``Store.sample_table``). Or ``table`` (str): a table
        file written by ``fpo export --format table``.
    sample_count (int, default 4): spp, as for every Mitsuba sampler.
    k (int, default 1): with a store, >= 2 serves the k subsets of stored
        sets of spp * k points split into k (``Store.sample_table(k=...)``).
    method (str, default: any FPO method; "fpo-nrooks" with strata): with a
        store, serve the sets of this method.
    strata (str, default "none"): with a store, "pixel" or "all" serves
        n-rooks sets with the stratum-keeping shift (sample.h, "2D with
        strata") on the film position or on every 2D dimension, so that a
        pixel's spp film positions (and, with "all", every 2D dimension's
        samples) are exactly n-rooks. With a table file, the table's entry
        flags decide.
    seed (int, default 0): the sampler seed, added (mod 2^32) to the seed that
        ``mi.render(seed=...)`` passes.
    samples_per_pass (int, default sample_count): must equal the integrator's
        ``samples_per_pass`` when that is set (Python samplers cannot read it).
    width (int, default 0): the film width in pixels. With it, lane pixel p is
        pixel (p mod width, p div width) of the C sampler (relative to the
        crop window); without it, pixel (p, 0).

What each call returns. JIT variants (``llvm_*``, ``cuda_*``) run one
wavefront: lane l of ``seed(s, W)`` is pixel p = l div P and sample
j = pass * P + (l mod P), P = samples_per_pass, pass the number of
``advance()`` calls since ``seed``. Scalar variants seed once per pixel with
Mitsuba's per-pixel seed value q: pixel (q, 0), and sample j counts the
``advance()`` calls since that seed. The d-th ``next_1d``/``next_2d`` call
since the last ``seed``/``advance`` is dimension d (1D and 2D calls share
the counter). With a strata entry (``strata`` "pixel" or "all") the counter
starts at the pixel dimension 0xffffffff instead of 0: the first call, which
is Mitsuba's film position, is PixelSampler's ``get_pixel_2d()`` and the
d-th call after it is dimension d - 1, as in pbrt-v4's flow. Each call returns
exactly ``fpo_sample_2d`` / ``fpo_sample_1d``
of sample.h for (table entry of spp, px, py, j, d, seed) - the C sampler's
samples - computed in JIT variants by Dr.Jit array operations (a gather from
the table, uint32 hashes, selects; traced loops keep the dimension counter as
loop state) and in scalar variants by the compiled header.
"""
from __future__ import annotations

import os
from typing import Any, Dict, Optional

import numpy as np

from .sampler import (FLAG_STRATA_ALL, FLAG_STRATA_PIXEL, PIXEL_DIM, Sampler as _NumpySampler, check_table,
                      read_table, table_entries)

# sample.h constants (the specification; tests compare with the C functions).
_G = 0x9E3779B9
_SALT_U = 0x68E31DA4
_SALT_V = 0xB5297A4D
_BELOW_ONE = 1.0 - 2.0 ** -24
_M32 = 0xFFFFFFFF


class _Shared:
    """Tables per spp, kept outside the sampler's attributes so that Dr.Jit
    never treats them as loop state (only the per-lane keys and counters are)."""

    def __init__(self, store: Optional[str], table_path: Optional[str], k: int, method: Optional[str],
                 strata: str = "none") -> None:
        self.store = store
        self.k = k
        self.method = method
        self.strata = strata
        self.table_path = table_path
        self.numpy_tables: Dict[int, np.ndarray] = {}
        self.jit_tables: Dict[int, Any] = {}

    def table(self, spp: int) -> np.ndarray:
        if spp not in self.numpy_tables:
            if self.table_path is not None:
                table = read_table(self.table_path)
            else:
                from . import Store
                with Store(self.store) as store:
                    table = store.sample_table([spp], k=self.k, method=self.method, strata=self.strata)
            self.numpy_tables[spp] = table
        return self.numpy_tables[spp]


def _dr_mix(x):
    x = x ^ (x >> 17)
    x = x * 0xED5AD4BB
    x = x ^ (x >> 11)
    x = x * 0xAC4C1B51
    x = x ^ (x >> 15)
    x = x * 0x31848BAB
    return x ^ (x >> 14)


def _dr_permute(dr, UInt32, i, l: int, p, power_of_two: bool):
    """sample.h's permute(i, l, p) on Dr.Jit arrays; the cycle walk is a
    symbolic while loop (skipped when l is a power of two: one round suffices)."""
    m = l - 1
    for s in (1, 2, 4, 8, 16):
        m |= m >> s

    def round_(i):
        i = i ^ p
        i = i * 0xE170893D
        i = i ^ (p >> 16)
        i = i ^ ((i & m) >> 4)
        i = i ^ (p >> 8)
        i = i * 0x0929EB3F
        i = i ^ (p >> 23)
        i = i ^ ((i & m) >> 1)
        i = i * (1 | (p >> 27))
        i = i * 0x6935FA69
        i = i ^ ((i & m) >> 11)
        i = i * 0x74DCB303
        i = i ^ ((i & m) >> 2)
        i = i * 0x9E501CC3
        i = i ^ ((i & m) >> 2)
        i = i * 0xC860A3DF
        i = i & m
        return i ^ (i >> 5)

    i = round_(UInt32(i))
    if not power_of_two:
        i = dr.while_loop(state=(i,), cond=lambda i: i >= l, body=lambda i: (round_(i),),
                          labels=("i",), label="fpo_permute")[0]
    i = i + (((p >> 16) * l) >> 16)
    return dr.select(i >= l, i - l, i)


def _make_class(mi, dr):
    UInt32 = mi.UInt32
    Float = mi.Float
    jit = dr.is_jit_v(Float)

    class FpoSampler(mi.Sampler):
        """fpo-tiles sampler (see fpotiles.mitsuba)."""

        def __init__(self, props: "mi.Properties", shared: Optional[_Shared] = None) -> None:
            mi.Sampler.__init__(self, props)
            # props lives only as long as this call (keep none of it).
            store, table = props.get("store", ""), props.get("table", "")
            if shared is None:
                if bool(store) == bool(table):
                    raise ValueError("fpo sampler: give exactly one of the properties 'store' and 'table'")
                shared = _Shared(os.fspath(store) if store else None, os.fspath(table) if table else None,
                                 int(props.get("k", 1)), props.get("method", "") or None,
                                 str(props.get("strata", "none")))
            self.shared = shared
            self.base_seed = int(props.get("seed", 0)) & _M32
            self.width = int(props.get("width", 0))
            self.spp_per_pass = int(props.get("samples_per_pass", 0))
            self.entry_spp = 0
            self.dim0 = 0
            # Per-lane state (loop state in traced loops): the pixel key, the
            # sample index and the dimension counter.
            self.key = UInt32(0)
            self.index = UInt32(0)
            self.dim = UInt32(0)

        # -- set-up ---------------------------------------------------------

        def _entry(self):
            spp = mi.Sampler.sample_count(self)
            table = self.shared.table(spp)
            entry = _NumpySampler(table, spp)  # checks the table has spp
            rows = table_entries(table)[entry.entry]
            return table, entry, rows

        def seed(self, seed, wavefront_size: int = _M32) -> None:
            table, entry, rows = self._entry()
            self.table_np, self.numpy_sampler, self.row = table, entry, rows
            spp = rows["spp"]
            # With strata the first call (the film position) is the pixel dimension.
            self.dim0 = PIXEL_DIM if rows["flags"] & (FLAG_STRATA_PIXEL | FLAG_STRATA_ALL) else 0
            if jit:
                if spp not in self.shared.jit_tables:
                    self.shared.jit_tables[spp] = Float(table)
                if wavefront_size == _M32:
                    wavefront_size = 1
                per_pass = self.spp_per_pass or spp
                if spp % per_pass:
                    raise ValueError(f"fpo sampler: sample_count {spp} is not a multiple of samples_per_pass {per_pass}")
                lane = dr.arange(UInt32, wavefront_size)
                pixel = lane // per_pass
                if self.width > 0:
                    px, py = pixel % self.width, pixel // self.width
                else:
                    px, py = pixel, dr.zeros(UInt32, wavefront_size)
                # Opaque, so that another seed reuses the compiled kernel.
                s = UInt32(seed) + self.base_seed
                dr.make_opaque(s)
                self.key = _dr_mix(_dr_mix(_dr_mix(s + _G) ^ (px + ((2 * _G) & _M32))) ^ (py + ((3 * _G) & _M32)))
                self.index = lane % per_pass
                self.per_pass = per_pass
            else:
                self.px = int(seed) & _M32
                self.index = 0
            self.dim = dr.full(UInt32, self.dim0, wavefront_size) if jit else self.dim0

        def advance(self) -> None:
            # No super() call: in Mitsuba 3.9 it would run this override again.
            if jit:
                self.index = self.index + self.per_pass
                self.dim = dr.full(UInt32, self.dim0, dr.width(self.index))
            else:
                self.index += 1
                self.dim = self.dim0

        def schedule_state(self) -> None:
            if jit:
                dr.schedule(self.key, self.index, self.dim)

        # -- samples --------------------------------------------------------

        def _jit_key(self):
            h = _dr_mix(self.key ^ (self.dim + ((4 * _G) & _M32)))
            self.dim = self.dim + 1
            spp = self.row["spp"]
            j = _dr_permute(dr, UInt32, self.index, spp, h, spp & (spp - 1) == 0)
            return h, j

        @staticmethod
        def _jit_unit(word):
            return Float(word >> 8) * (2.0 ** -24)

        def next_1d(self, active=True):
            if not jit:
                x = self.numpy_sampler_1d(self.dim)
                self.dim = (self.dim + 1) & _M32
                return x
            h, j = self._jit_key()
            x = (Float(j) + self._jit_unit(_dr_mix(h ^ _SALT_U))) * self.row["inv_spp"]
            return dr.minimum(x, _BELOW_ONE)

        def next_2d(self, active=True):
            if not jit:
                x, y = self.numpy_sampler_2d(self.dim)
                self.dim = (self.dim + 1) & _M32
                return mi.Point2f(x, y)
            dim = self.dim
            h, j = self._jit_key()
            row = self.row
            a, b = _dr_mix(h ^ _SALT_U), _dr_mix(h ^ _SALT_V)
            s = ((((a & 0xFF) << 8) | (b & 0xFF)) * row["sets"]) >> 16
            at = row["offset"] + 2 * (s * row["n"] + j)
            table = self.shared.jit_tables[row["spp"]]
            x = dr.gather(Float, table, at) + self._jit_unit(a)
            y = dr.gather(Float, table, at + 1) + self._jit_unit(b)
            x = dr.minimum(dr.select(x >= 1, x - 1, x), _BELOW_ONE)
            y = dr.minimum(dr.select(y >= 1, y - 1, y), _BELOW_ONE)
            flags = row["flags"]
            if flags & (FLAG_STRATA_PIXEL | FLAG_STRATA_ALL):
                xs = self._jit_strata(table, dr.gather(Float, table, at), a)
                ys = self._jit_strata(table, dr.gather(Float, table, at + 1), b)
                if flags & FLAG_STRATA_ALL:
                    x, y = xs, ys
                else:
                    pixel = dim == PIXEL_DIM
                    x, y = dr.select(pixel, xs, x), dr.select(pixel, ys, y)
            return mi.Point2f(x, y)

        def _jit_strata(self, table, z0, word):
            """sample.h's fpo_sample_strata_shift on Dr.Jit arrays."""
            row = self.row
            l = row["spp"]

            def col(q):
                return (((q >> 12) * l) + (((q & 0xFFF) * l) >> 12)) >> 12

            u = word >> 8
            z = UInt32(z0 * 16777216.0)
            k = col(z) + col(u)
            k = dr.select(k >= l, k - l, k)
            r = ((z * l) + (u * l)) & 0xFFFFFF
            x = (Float(k) + Float(r) * (2.0 ** -24)) * row["inv_spp"]
            lo = dr.gather(Float, table, row["bounds"] + 2 * k)
            hi = dr.gather(Float, table, row["bounds"] + 2 * k + 1)
            return dr.minimum(dr.maximum(x, lo), hi)

        # scalar variants: one compiled call per sample
        def numpy_sampler_2d(self, dim: int):
            from . import _core
            s = self.numpy_sampler
            return _core.sample_2d_one(s.table, s.entry, self.px, 0, self.index, dim, self.base_seed)

        def numpy_sampler_1d(self, dim: int):
            from . import _core
            s = self.numpy_sampler
            return _core.sample_1d_one(s.table, s.entry, self.px, 0, self.index, dim, self.base_seed)

        # -- copies ---------------------------------------------------------

        def _copy(self):
            props = mi.Properties("fpo")
            props["sample_count"] = mi.Sampler.sample_count(self)
            props["seed"] = self.base_seed
            props["width"] = self.width
            props["samples_per_pass"] = self.spp_per_pass
            return FpoSampler(props, self.shared)

        def fork(self):
            return self._copy()

        def clone(self):
            return self._copy()

        def to_string(self) -> str:
            return (f"FpoSampler[sample_count={mi.Sampler.sample_count(self)}, seed={self.base_seed}, "
                    f"store={self.shared.store or self.shared.table_path!r}]")

    return FpoSampler


def register(name: str = "fpo") -> type:
    """Registers the sampler plugin ``name`` (default ``"fpo"``) for the
    Mitsuba variant that is set now (call ``mi.set_variant`` first; register
    again after switching variants). Returns the sampler class."""
    import drjit as dr
    import mitsuba as mi

    if mi.variant() is None:
        raise RuntimeError("fpotiles.mitsuba.register(): call mitsuba.set_variant() first")
    cls = _make_class(mi, dr)
    mi.register_sampler(name, lambda props: cls(props))
    return cls
