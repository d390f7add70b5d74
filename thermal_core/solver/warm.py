"""Load the compiled time loop ahead of the first design: ``warm_kernels()``.

The numba kernels of :mod:`thermal_core.solver.kernels` are compiled with
``@njit(cache=True)``: numba writes the machine code next to the source
(``thermal_core/solver/__pycache__/*.nbi, *.nbc``; for an installed package whose directory
is not writable, into the user cache, or into ``NUMBA_CACHE_DIR`` when set) and a fresh
process loads it instead of compiling (numba documentation, "Cache sharing" and
``NUMBA_CACHE_DIR``). Loading still costs a few tenths of a second and the first
compilation after an install or an edit of ``kernels.py`` about 8 s, so
:func:`warm_kernels` runs a two-node problem through every method once: ``make install``
calls it (``python -m thermal_core.solver.warm``) so that the cache exists before the first
run, and every worker of the optimiser's process pool calls it at start
(:mod:`optimizer.backends`), so that no design pays for it. It also loads the kernels of the
loss model's load passes (:func:`thermal_core.losses.kernels.warm_loss_kernels`).

The problem has the argument types of every simulation (float64 C-contiguous rows, int64
index arrays), so the kernel is not compiled again for a real network. The conductance
kernels of :mod:`thermal_core.network.compiled` are loaded in the same call
(:func:`~thermal_core.network.compiled.warm_conductance_kernels`), and the geometry's
classification and free-width kernels that every model build runs
(:func:`~thermal_core.geometry.compiled.warm_geometry_kernels`).
"""

from __future__ import annotations

import time

import numpy as np

__all__ = ["warm_kernels"]


def warm_kernels() -> dict:
    """Compile or load the time loop; ``{"seconds", "cache_hits", "cache_misses"}``.

    ``cache_misses`` > 0 means the machine code was compiled (and written to the cache)
    in this call; 0 with ``cache_hits`` > 0 means it was loaded from the cache.
    """
    from thermal_core.compiled_math import cache_counts
    from thermal_core.geometry.compiled import warm_geometry_kernels
    from thermal_core.losses.kernels import warm_loss_kernels
    from thermal_core.network.compiled import warm_conductance_kernels
    from thermal_core.solver.kernels import _transient_kernel
    from thermal_core.solver.methods import METHODS
    from thermal_core.solver.problem import make_problem, time_grid
    from thermal_core.solver.transient import solve_transient

    t0 = time.perf_counter()
    pb = make_problem(["a", "b"], np.array([1e3, 2e3]), time_grid(2.0, 1.0),
                      link_a=[0, 1], link_b=[1, -1], conductance_W_per_K=[2.0, 1.0],
                      flow_from=[0], flow_to=[1], capacity_flow_W_per_K=[0.5],
                      power_W=[1.0, 0.0], power_temp_coeff_per_K=[1e-3, 0.0],
                      power_ref_C=[20.0, 20.0], ambient_C=20.0)
    for method in METHODS:
        solve_transient(pb, method=method)
    loss_kernels = warm_loss_kernels()  # the loss model's load passes
    network = warm_conductance_kernels()  # conductances, mist and capacity flows
    geometry = warm_geometry_kernels()  # classification and free widths of a model build
    counts = [cache_counts((_transient_kernel, *loss_kernels)), network, geometry]
    return {"seconds": time.perf_counter() - t0,
            **{k: sum(c[k] for c in counts) for k in ("cache_hits", "cache_misses")}}


if __name__ == "__main__":
    r = warm_kernels()
    how = "compiled and cached" if r["cache_misses"] else "loaded from the cache"
    print(f"gearheat: solver, loss, conductance and geometry kernels {how} in "
          f"{r['seconds']:.1f} s")
