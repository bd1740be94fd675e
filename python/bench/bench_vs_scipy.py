"""quatregion vs scipy, in one process: medians of repeated timings and the ratios.

    python python/bench/bench_vs_scipy.py [--n 1000000] [--repeat 7] [--out table.md]

Writes a Markdown table (stdout, and --out if given) that the README quotes. float64,
random unit quaternions / angles / matrices, convention ZYX (intrinsic). The calls of one
row are timed in turn (interleaved), medians reported, ratios of the medians.
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import sys
import time

import numpy as np
import scipy
from scipy.spatial.transform import Rotation as SR

import quatregion as qr


def interleaved(fns, repeat: int, number: int = 1):
    """Median seconds per call of each of `fns`, sampled in turn: sample k of every function is
    taken back to back (scipy, quatregion, Rotation, ...), so that all of them see the same
    load on a shared machine and their ratio is not skewed by a busy minute. A sample is
    `number` calls; every call that returns a new array allocates it, so first-touch page
    faults count for both sides."""
    live = [f for f in fns if f is not None]
    for f in live:
        f()  # warm up (imports, caches)
    ts = [[] for _ in live]
    for _ in range(repeat):
        for i, f in enumerate(live):
            t0 = time.perf_counter()
            for _ in range(number):
                f()
            ts[i].append((time.perf_counter() - t0) / number)
    meds = iter([statistics.median(t) for t in ts])
    return [next(meds) if f is not None else float("nan") for f in fns]


def cpu_name() -> str:
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=1_000_000)
    ap.add_argument("--repeat", type=int, default=7)
    ap.add_argument("--out", default=None)
    args = ap.parse_args()
    n, rep = args.n, args.repeat
    load_start = os.getloadavg()[0]
    rng = np.random.default_rng(1)
    q_wxyz = rng.normal(size=(n, 4))
    q_wxyz /= np.linalg.norm(q_wxyz, axis=1, keepdims=True)
    q_xyzw = np.ascontiguousarray(np.roll(q_wxyz, -1, axis=1))
    e = rng.uniform(-3.0, 3.0, size=(n, 3))
    e[:, 1] = rng.uniform(-1.5, 1.5, size=n)
    m = SR.from_quat(q_xyzw).as_matrix()
    seq = "ZYX"
    one = q_wxyz[0].copy()
    one_xyzw = q_xyzw[0].copy()

    rows = []

    def row(name, t_scipy, t_qr, t_rot, target):
        rows.append((name, t_scipy, t_qr, t_rot, target))

    def timed(name, scipy_fn, qr_fn, rot_fn, target):
        rows.append((name, *interleaved([scipy_fn, qr_fn, rot_fn], rep), target))

    timed("quat -> Euler", lambda: SR.from_quat(q_xyzw).as_euler(seq),
          lambda: qr.quat2euler(q_wxyz, seq), lambda: qr.Rotation.from_quat(q_xyzw).as_euler(seq), 12)
    timed("quat -> Euler, scalar-last input", lambda: SR.from_quat(q_xyzw).as_euler(seq),
          lambda: qr.quat2euler(q_xyzw, seq, scalar_first=False), None, 12)
    timed("Euler -> quat", lambda: SR.from_euler(seq, e).as_quat(), lambda: qr.euler2quat(e, seq),
          lambda: qr.Rotation.from_euler(seq, e).as_quat(), 100)
    # quat -> matrix, also into one reused out= array (scipy has no out=; its column is the
    # same call): what a loop over chunks pays once its output is allocated. And the floor of
    # a call that returns a fresh (n, 3, 3) float64 array of numpy's memory: the kernel zeroing
    # its pages plus one write (np.ones), no conversion at all.
    out9 = np.empty((n, 3, 3))
    t_scipy_matrix, t_qm, t_rm, t_qm_out, t_floor = interleaved(
        [lambda: SR.from_quat(q_xyzw).as_matrix(), lambda: qr.quat2matrix(q_wxyz),
         lambda: qr.Rotation.from_quat(q_xyzw).as_matrix(), lambda: qr.quat2matrix(q_wxyz, out=out9),
         lambda: np.ones((n, 3, 3))], rep)
    row("quat -> matrix", t_scipy_matrix, t_qm, t_rm, 5)
    row("quat -> matrix, into a reused out= array", t_scipy_matrix, t_qm_out, float("nan"), 5)
    timed("matrix -> quat", lambda: SR.from_matrix(m).as_quat(), lambda: qr.matrix2quat(m),
          lambda: qr.Rotation.from_matrix(m).as_quat(), 5)
    # Per call: many short samples (200 calls, ~0.5 ms), so that on a loaded machine most run
    # unpreempted and the median is the call's own cost, not the scheduler's.
    reps = 101 if n < 100_000 else 401
    rows.append(("one quaternion -> Euler (per call)", *interleaved(
        [lambda: SR.from_quat(one_xyzw).as_euler(seq), lambda: qr.quat2euler(one, seq),
         lambda: qr.Rotation.from_quat(one_xyzw).as_euler(seq)], reps, 200), None))

    def fmt_t(t):
        if t != t:
            return "-"
        return f"{t * 1e6:.2f} us" if t < 1e-3 else f"{t * 1e3:.2f} ms"

    load_end = os.getloadavg()[0]
    lines = [
        f"quatregion {qr.__version__} ({qr.simd_level()}, "
        f"QUATREGION_NUM_THREADS={os.environ.get('QUATREGION_NUM_THREADS', 'unset')}) vs scipy "
        f"{scipy.__version__}, numpy {np.__version__}, Python {platform.python_version()}; "
        f"N = {n} float64 (one-call row: 1 quaternion, median of {reps} batches of 200 calls); "
        f"median of {rep}; {cpu_name()}, {os.cpu_count()} cores, load average "
        f"{load_start:.1f} at the start and {load_end:.1f} at the end (a shared machine: "
        "ratios, not times, compare).",
        "",
        "| conversion | scipy | quatregion functions | ratio | quatregion.Rotation | ratio | target |",
        "| --- | ---: | ---: | ---: | ---: | ---: | --- |",
    ]
    for name, ts, tq, tr, target in rows:
        rq = ts / tq
        rr = ts / tr if tr == tr else float("nan")
        tgt = f">= {target}x (Rotation >= {target / 1.5:.3g}x)" if target else "<= 2 us (Rotation <= 3 us)"
        lines.append(f"| {name} | {fmt_t(ts)} | {fmt_t(tq)} | {rq:.1f}x | {fmt_t(tr)} | "
                     f"{'-' if rr != rr else f'{rr:.1f}x'} | {tgt} |")
    lines += [
        "",
        f"Floor of a fresh numpy output: `np.ones((N, 3, 3))` alone (page zeroing plus one write, "
        f"no conversion) takes {fmt_t(t_floor)}, {t_scipy_matrix / t_floor:.1f}x less than "
        "scipy's quat -> matrix. quatregion's large outputs come from its output pool "
        "(docs/python.md, Memory), memory already mapped by an earlier call, so a repeated "
        "call does not pay that floor; the out= row writes into an array the caller keeps.",
    ]
    text = "\n".join(lines) + "\n"
    sys.stdout.write(text)
    if args.out:
        with open(args.out, "w") as f:
            f.write(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
