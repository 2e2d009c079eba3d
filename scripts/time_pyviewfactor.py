"""Time pyviewfactor's view-factor kernel (SA-30, numba) on the pairs of benches/viewfactor.rs.

The kernel `pyviewfactor.pvf_integrators.compute_viewfactor_sa30` is called from a numba
loop (no Python call per pair), so the time per pair is the kernel's own. Prints one JSON
line per pair: {"pair", "us_per_pair", "a_f_ab"} with A_A F_AB (the bench prints radcol's
value of the same quantity for comparison).

    python3 scripts/time_pyviewfactor.py [--repeat 7] [--n 20000] [--set FILE]

With --set FILE (JSON: {"name": ..., "a": [triangles], "b": [triangles]}, triangle i of a
paired with triangle i of b) it also times the kernel over that set of pairs, one numba loop
over all of them, and prints {"pair": name, "us_per_pair": mean time per pair, "pairs": n}.

Needs numpy, numba and pyviewfactor (a peer for checks, not a dependency of radcol).
"""

import argparse
import json
import time

import numpy as np
from numba import njit
from pyviewfactor.pvf_integrators import compute_viewfactor_sa30

# the pairs of benches/viewfactor.rs (A emits, B receives; normals face each other)
PAIRS = {
    "triangle": (
        [[0.0, 0.0, 0.0], [1.0, 0.1, 0.0], [0.2, 0.9, 0.0]],
        [[0.1, 0.2, 1.0], [0.3, 1.1, 1.2], [1.2, 0.1, 0.9]],
    ),
    "quad": (
        [[0.0, 0.0, 0.0], [1.0, 0.0, 0.1], [1.1, 1.0, 0.2], [0.1, 1.0, 0.1]],
        [[0.2, -0.3, 1.0], [0.1, 0.9, 1.6], [1.1, 1.0, 1.4], [1.2, -0.2, 0.8]],
    ),
}


@njit(cache=False)
def loop(pts1, pts2, constante, n):
    s = 0.0
    for _ in range(n):
        s += compute_viewfactor_sa30(pts1, pts2, constante)
    return s


@njit(cache=False)
def loop_set(pts1, pts2, constante, n):
    s = 0.0
    for _ in range(n):
        for i in range(pts1.shape[0]):
            s += compute_viewfactor_sa30(pts1[i], pts2[i], constante)
    return s


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=7, help="timed runs per pair (the best is kept)")
    ap.add_argument("--n", type=int, default=20000, help="kernel calls per timed run")
    ap.add_argument("--set", help="JSON file with a set of triangle pairs to time as one")
    args = ap.parse_args()
    for name, (a, b) in PAIRS.items():
        a = np.array(a)
        b = np.array(b)
        # pyviewfactor: compute_viewfactor_sa30(receiver, emitter, 4π A_emitter) = F(emitter → receiver)
        # A emits: F_AB·4π·A_A / (4π) ... with constante = 4π gives A_A F_AB directly
        const = 4.0 * np.pi
        loop(b, a, const, 1)  # compile
        best = float("inf")
        for _ in range(args.repeat):
            t0 = time.perf_counter()
            loop(b, a, const, args.n)
            best = min(best, time.perf_counter() - t0)
        x = compute_viewfactor_sa30(b, a, const)
        print(json.dumps({"pair": name, "us_per_pair": best / args.n * 1e6, "a_f_ab": x}))
    if args.set:
        with open(args.set) as f:
            spec = json.load(f)
        a = np.array(spec["a"], dtype=float)
        b = np.array(spec["b"], dtype=float)
        const = 4.0 * np.pi
        loop_set(b, a, const, 1)  # compile
        reps = max(1, args.n // len(a))
        best = float("inf")
        for _ in range(args.repeat):
            t0 = time.perf_counter()
            loop_set(b, a, const, reps)
            best = min(best, time.perf_counter() - t0)
        print(json.dumps({"pair": spec["name"], "us_per_pair": best / (reps * len(a)) * 1e6, "pairs": len(a)}))


if __name__ == "__main__":
    main()
