# SPDX-License-Identifier: MIT
"""fpotiles: farthest-point optimized blue-noise point sets from Python.

Look stored sets up as numpy arrays (read-only views of the runtime's decoded
points, no copy), list a store, measure point sets exactly, and evaluate the
fpo-tiles sampler over numpy arrays. ``fpotiles.mitsuba`` registers the
sampler with Mitsuba 3.

    >>> import fpotiles
    >>> with fpotiles.Store() as store:              # the default store, or Store("my-store.fpo")
    ...     points = store.find(1024)            # (1024, 2) float64, read-only
    ...     q = fpotiles.measure(points)          # q.delta_min, q.delta_avg, ...

Every failure raises :class:`fpotiles.Error` (a subclass per result code)
carrying the library's ``code`` and ``message``.
"""
from __future__ import annotations

import os
import pathlib
from typing import List, NamedTuple, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

from . import _args, _core
from ._errors import (BufferTooSmallError, BusyError, CannotOpenError, CorruptError, Error, InternalError,
                      InvalidArgumentError, InvalidHandleError, NotAStoreError, NotFoundError,
                      OrderNotFoundError, OutOfMemoryError, PartitionNotFoundError, UnsupportedVersionError)
from .sampler import SAMPLER_DEFAULTS, Sampler, _RenamedKeys, check_table, read_table

__all__ = [
    "Store", "PointSet", "CatalogEntry", "Quality", "measure", "d_max", "version", "default_store_path",
    "Sampler", "check_table", "read_table", "SAMPLER_DEFAULTS",
    "Error", "NotFoundError", "InvalidArgumentError", "InvalidHandleError", "CannotOpenError",
    "NotAStoreError", "UnsupportedVersionError", "CorruptError", "OutOfMemoryError", "InternalError",
    "PartitionNotFoundError", "BufferTooSmallError", "OrderNotFoundError", "BusyError",
]

__version__ = "0.1.0"

#: The newest store schema version the bundled runtime reads.
STORE_SCHEMA_VERSION: int = _core.STORE_SCHEMA_VERSION


def version() -> str:
    """The bundled runtime library's version (``fpo_version()``), e.g. ``"0.1.0"``."""
    return _core.VERSION


class CatalogEntry(NamedTuple):
    """One (method, n, subset count) group of a store, as ``fpo_store_catalog()`` lists it."""

    method: str
    """The sets' method, e.g. ``"fpo-global"``."""
    n: int
    """Points per set."""
    subset_count: int
    """Subsets k: 1 for the plain sets."""
    seed_count: int
    """Distinct seeds stored (with such a partition when subset_count >= 2)."""
    partition_methods: Tuple[str, ...]
    """subset_count >= 2: the partition methods present, sorted; () for 1."""

    @property
    def k(self) -> int:
        """Deprecated: :attr:`subset_count`."""
        _args.warn_renamed("CatalogEntry.k", "CatalogEntry.subset_count")
        return self.subset_count

    @property
    def seeds(self) -> int:
        """Deprecated: :attr:`seed_count`."""
        _args.warn_renamed("CatalogEntry.seeds", "CatalogEntry.seed_count")
        return self.seed_count


class Quality(NamedTuple):
    """Exact toroidal mindist statistics of a point set (``fpo_measure()``)."""

    d_min: float
    """Global mindist: the smallest pairwise toroidal distance."""
    d_avg: float
    """Average over points of the distance to the nearest other point."""
    d_max: float
    """sqrt(2 / (sqrt(3) n)), the hexagonal packing's mindist."""
    delta_min: float
    """d_min / d_max (δ_X)."""
    delta_avg: float
    """d_avg / d_max (δ̄_X)."""


PointSet = _core.PointSet
PointSet.__doc__ = """A looked-up set with its metadata (from :meth:`Store.lookup`).

Attributes (read-only):
    points: (n, 2) float64 read-only view, in subset order when subset_count > 1.
    permutation: for subset_count > 1, uint32 (n,) view: position i holds the
        stored index of the point at position i; None for a plain set.
    stored_seed, method, set_id: the stored set's seed (the value its generator
        ran with, not a seed index), method and set_id.
    subset_count: k (1 for a plain set); partition_method: "" for k = 1.
    len(set): n.
    seed, subsets: deprecated old names of stored_seed and subset_count.
"""


_BUNDLED_STORE = pathlib.Path(__file__).resolve().parent / "data" / "default-store.fpo"


def default_store_path() -> Optional[str]:
    """The store :class:`Store` opens without a path: ``$FPO_STORE`` when set
    and not empty (that path alone, whether it exists or not), else the store
    bundled in this package (``fpotiles/data/default-store.fpo``), else the
    runtime library's default store (``fpo_default_store_path()``); None when
    there is none."""
    env = os.environ.get("FPO_STORE")
    if env:
        return env
    if _BUNDLED_STORE.is_file():
        return str(_BUNDLED_STORE)
    return _core.c_default_store_path()


class Store:
    """An fpo-tiles store (the SQLite file ``fpo generate`` writes), opened read-only.

    Args:
        path: the store file; None: the default store (:func:`default_store_path`).
        immutable: the file is on read-only media and nobody changes it while
            it is open (SQLite ``immutable=1``, no locking).
        cache_bytes: bound of the decoded-set cache (default 4 MiB; 0 disables it).

    Raises:
        CannotOpenError, NotAStoreError, UnsupportedVersionError, CorruptError:
            as ``fpo_store_open()`` reports them.
        NotFoundError: no path given and no default store exists.
        InvalidArgumentError: an empty path, or one with a NUL character.

    A store is a context manager; :meth:`close` (or leaving the ``with``) frees
    the connection. Arrays returned earlier stay valid after closing.
    Lookups release the GIL, so threads may share a store; :meth:`close`
    while another thread is in a call takes effect for every later call, and
    the connection is freed when the calls in flight have ended.
    """

    def __init__(self, path: Union[str, "os.PathLike[str]", None] = None, *, immutable: bool = False,
                 cache_bytes: Optional[int] = None) -> None:
        if path is None:
            path = default_store_path()
            if path is None:
                raise NotFoundError(1, "no default store: pass a path, set $FPO_STORE, or make one with "
                                       "scripts/make-default-store")
        self._path = _args.path("store", path)
        cache = None if cache_bytes is None else _args.uint64("cache_bytes", cache_bytes)
        self._store = _core.Store(self._path, bool(immutable), cache)

    @property
    def path(self) -> str:
        """The path the store was opened from."""
        return self._path

    def _query(self, n: int, seed_index: int, subset_count: int, method: Optional[str],
               partition_method: Optional[str], nearest_above: bool, nested: bool, order_method: Optional[str],
               k: Optional[int]) -> tuple:
        subset_count = _args.renamed("k", "subset_count", k, subset_count, 1)
        return (_args.uint32("n", n), _args.uint32("seed_index", seed_index),
                _args.uint32("subset_count", subset_count),
                _args.text("method", method), _args.text("partition_method", partition_method),
                bool(nearest_above), bool(nested), _args.text("order_method", order_method))

    def find(self, n: int, seed_index: int = 0, subset_count: int = 1, method: Optional[str] = None, *,
             partition_method: Optional[str] = None, nearest_above: bool = False, nested: bool = False,
             order_method: Optional[str] = None, k: Optional[int] = None) -> npt.NDArray[np.float64]:
        """The set of ``n`` points at ``seed_index`` as an (n, 2) float64 array.

        The array is a read-only view of the runtime's decoded set (no copy);
        it keeps the set alive. Coordinates are in [0, 1), exactly as stored.

        Args:
            n: points.
            seed_index: the i-th stored seed of that n, ascending, from 0.
            subset_count: subsets k; with k >= 2 the points come in subset
                order, subset j being rows [j*n/k, (j+1)*n/k).
            method: e.g. ``"fpo-global"``; None means any FPO method (the best
                set per seed by average mindist).
            partition_method: ``"greedy"`` or ``"refined"``; None: the best present.
            nearest_above: when n is not stored use the smallest stored n' > n
                (the array then has n' rows) instead of raising.
            nested: the points in a stored nested order (``fpo order``,
                ``fpo generate --progressive``): every power-of-two prefix is a
                well-spaced set; only sets with such an order count (k = 1).
            order_method: with nested, ``"greedy"``, ``"halving"`` or
                ``"progressive"``; None: the best present.
            k: deprecated old name of subset_count (a DeprecationWarning).

        Raises:
            NotFoundError: no set of n points (the message names the nearest
                stored n below and above), or no such seed index.
            PartitionNotFoundError: the set has no partition into k subsets.
            OrderNotFoundError: nested, and no set of n (or above, with
                nearest_above) has a nested order.
            CorruptError: the set's stored data break the format.
        """
        return self._store.find(*self._query(n, seed_index, subset_count, method, partition_method, nearest_above,
                                             nested, order_method, k))

    def lookup(self, n: int, seed_index: int = 0, subset_count: int = 1, method: Optional[str] = None, *,
               partition_method: Optional[str] = None, nearest_above: bool = False, nested: bool = False,
               order_method: Optional[str] = None, k: Optional[int] = None) -> PointSet:
        """Like :meth:`find`, but returns a :class:`PointSet` with the set's
        metadata (stored_seed, method, set_id, subset_count, permutation,
        order_method) beside its points."""
        return self._store.lookup(*self._query(n, seed_index, subset_count, method, partition_method, nearest_above,
                                               nested, order_method, k))

    def catalog(self) -> List[CatalogEntry]:
        """What the store holds: one entry per (method, n, subset count),
        ordered by method, n and subset count, every method included
        (baselines too)."""
        return [CatalogEntry(method, n, subset_count, seed_count, tuple(p for p in parts.split(",") if p))
                for method, n, subset_count, seed_count, parts in self._store.catalog()]

    def count(self, n: int, method: Optional[str] = None) -> int:
        """The number of distinct seeds stored for n (and method; None = any
        FPO method): the valid seed indices are 0 .. count - 1; 0 when n is
        not stored."""
        return self._store.count(_args.uint32("n", n), _args.text("method", method))

    def nearest(self, n: int, method: Optional[str] = None) -> Tuple[int, int]:
        """The nearest stored n strictly below and above n (and method), 0
        where there is none, as (below, above)."""
        return self._store.nearest(_args.uint32("n", n), _args.text("method", method))

    def sample_table(self, spp: Union[int, Sequence[int]], *, subset_count: Optional[int] = None,
                     seed_count: Optional[int] = None, method: Optional[str] = None, missing: Optional[str] = None,
                     strata: Optional[str] = None, k: Optional[int] = None,
                     seeds: Optional[int] = None, screen: Optional[str] = None) -> npt.NDArray[np.float32]:
        """A sampler table (the float32 layout of ``fpo/sample.h``) serving
        every spp given, from ``fpo_store_sample_table()``: the bytes of
        ``fpo export --format table``. Read-only.

        Every option left at None takes the runtime's default
        (``fpo_sampler_options_init()``, listed in :data:`SAMPLER_DEFAULTS`).

        Args:
            spp: one spp or a sequence of them (ints, 1 .. 65536 each).
            subset_count: 1: whole stored sets of n = spp points; k >= 2: the
                k subsets of stored sets of n = spp * k split into k.
            seed_count: use at most this many stored seeds (0: all).
            method: set method; None: the default for the strata setting
                (``"fpo-nrooks"`` with strata, plain FPO without);
                ``"fpo-net"`` sets get the XOR shift that keeps them nets.
            missing: what a spp the store lacks gets: ``"round-up"``: the
                whole sets of the smallest stored n > spp (the entry serves
                that n); ``"prefix"``: the first spp points of the next larger
                stored sets (flag FPO_SAMPLE_FLAG_PREFIX); ``"fail"``: raise
                NotFoundError.
            strata: ``"none"``; ``"pixel"`` or ``"all"``: serve n-rooks sets
                with the stratum-keeping shift on the pixel dimension
                (0xffffffff) or on every 2D dimension, so that a pixel's
                samples of such a dimension are exactly n-rooks (fpo.h,
                "Strata"). A prefix of a larger n-rooks set is not n-rooks.
            screen: ``"none"``; ``"keys"``: the store's optimised key tile
                (``fpo screen-keys``), so that neighbouring pixels' errors
                cancel (blue noise across the screen; fpo.h, "Screen-space
                keys"); its move replaces the strata setting, and method None
                means ``"fpo-net"``. No key tile: NotFoundError.
            k, seeds: deprecated old names of subset_count and seed_count (a
                DeprecationWarning).
        """
        table = _core.store_sample_table(self._store, _args.uint32_list("spp", spp, 1), **_options(
            subset_count=_args.renamed("k", "subset_count", k, subset_count),
            seed_count=_args.renamed("seeds", "seed_count", seeds, seed_count), method=method, missing=missing,
            strata=strata, screen=screen))
        return check_table(table)

    def sampler(self, spp: int, *, seed: Optional[int] = None, subset_count: Optional[int] = None,
                seed_count: Optional[int] = None, method: Optional[str] = None, missing: Optional[str] = None,
                strata: Optional[str] = None, k: Optional[int] = None, seeds: Optional[int] = None,
                screen: Optional[str] = None) -> "Sampler":
        """The library's sampler (``fpo_sampler_create()``) for ``spp`` as a
        vectorized :class:`Sampler` over its table: the same samples as the
        C call ``fpo_sampler_sample_2d()``, for numpy arrays of pixels.
        Arguments as for :meth:`sample_table` (None: the runtime's default);
        ``seed`` is the sampler seed. ``sampler.spp`` is the spp served: with
        ``missing="round-up"`` the stored n that served a missing spp
        (``sampler.info["requested_spp"]`` keeps the spp asked for)."""
        c = _core.CSampler(self._store, _args.uint32("spp", spp, 1), seed=_args.optional_uint32("seed", seed),
                           **_options(subset_count=_args.renamed("k", "subset_count", k, subset_count),
                                      seed_count=_args.renamed("seeds", "seed_count", seeds, seed_count),
                                      method=method, missing=missing, strata=strata, screen=screen))
        info = _RenamedKeys(c.info())
        return Sampler._trusted(c.table(), info["spp"], info["seed"], info)

    def schema_version(self) -> int:
        """The store's schema version (``PRAGMA user_version``)."""
        return self._store.schema_version()

    def close(self) -> None:
        """Closes the store; later calls raise InvalidHandleError. Idempotent."""
        self._store.close()

    @property
    def closed(self) -> bool:
        """Whether :meth:`close` was called."""
        return self._store.closed

    def __enter__(self) -> "Store":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def __repr__(self) -> str:
        return f"fpotiles.Store({self._path!r}{', closed' if self.closed else ''})"


def measure(points: npt.ArrayLike) -> Quality:
    """Exact toroidal mindist statistics of points in [0, 1)^2.

    Args:
        points: (n, 2) array-like, n >= 2 (converted to C-contiguous float64;
            a float64 C-contiguous array is used without copying).

    Returns:
        :class:`Quality` (d_min, d_avg, d_max, delta_min, delta_avg), computed
        by the runtime's ``fpo_measure()`` (grid search that finds every
        nearest neighbour; equals a brute-force loop bit for bit).

    Raises:
        InvalidArgumentError: fewer than 2 points or a coordinate outside [0, 1).
    """
    array = np.ascontiguousarray(points, dtype=np.float64)
    if array.ndim != 2 or array.shape[1] != 2:
        raise InvalidArgumentError(2, f"points must have shape (n, 2), not {array.shape}")
    return Quality(*_core.measure(array))


def d_max(n: int) -> float:
    """sqrt(2 / (sqrt(3) n)), the mindist of the hexagonal packing of n points."""
    return _core.d_max(_args.uint32("n", n))


def _options(*, subset_count: object, seed_count: object, method: object, missing: object, strata: object,
             screen: object = None) -> dict:
    """The sampler options as _core takes them, checked; None keeps the default."""
    return dict(k=_args.optional_uint32("subset_count", subset_count),
                seeds=_args.optional_uint32("seed_count", seed_count),
                method=_args.text("method", method),
                missing=_args.choice("missing", missing, SAMPLER_DEFAULTS["missing_names"]),
                strata=_args.choice("strata", strata, SAMPLER_DEFAULTS["strata_names"]),
                screen=_args.choice("screen", screen, SAMPLER_DEFAULTS["screen_names"]))
