#!/usr/bin/env python3
"""Markdown table of a quatregion_bench JSON file (--benchmark_out_format=json).

    bench/make_table.py BENCH.json [--size N] > table.md

Median ns per conversion (real time / N) of every BM_<conversion>/<impl>/<type>[/<seq>]/<N>
row; with repetitions the `_median` aggregates are used, otherwise the single runs. Ratios
are same-run: eigen/batch and scalar/batch (how many times faster batch is), and
fastmath/batch; xyzw/batch (scalar-last over scalar-first, 1.0 = same speed) and batch/mt
(speed-up of the threaded call). A second table puts the matrix rows beside their memory
floor (the `copy` rows: the same records read and written with no arithmetic; for rotate by
one quaternion, the vectors memcpy'd, beside Eigen's best route): copy/batch
(1.00 = the batch call runs at the floor) and eigen/copy (the most any kernel could be ahead
of Eigen). A third gives BM_rotate rows: Eigen's best route against batch, for one rotation
and for vector i by quaternion i. The header names the machine (CPU model from /proc/cpuinfo when the JSON
came from this machine, else the JSON's host name), the compiler and the flags.
"""
import argparse
import json
import re
import statistics
import sys
from collections import defaultdict

NAME = re.compile(r"^BM_(?P<conv>[a-z0-9]+)/(?P<impl>[a-z_0-9]+)/(?P<type>f32|f64)(?:/(?P<seq>[A-Za-z]{3}))?/(?P<n>\d+)(?:/real_time)?$")


def cpuinfo():
    """The first processor's fields of /proc/cpuinfo ({} where there is none)."""
    info = {}
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                k, sep, v = line.partition(":")
                if sep:
                    info.setdefault(k.strip(), v.strip())
    except OSError:
        pass
    return info


def cpu_model():
    return cpuinfo().get("model name")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("json")
    ap.add_argument("--size", type=int, help="only rows with this N")
    args = ap.parse_args()
    with open(args.json) as f:
        data = json.load(f)
    ctx = data.get("context", {})
    have_median = any(b.get("aggregate_name") == "median" for b in data["benchmarks"])
    times = defaultdict(list)  # (conv, type, seq, n) -> impl -> [ns per conversion]
    for b in data["benchmarks"]:
        if have_median and b.get("aggregate_name") != "median":
            continue
        name = b.get("run_name", b["name"])
        m = NAME.match(name)
        if not m:
            continue
        n = int(m["n"])
        if args.size and n != args.size:
            continue
        scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[b.get("time_unit", "ns")]
        key = (m["conv"], m["type"], m["seq"] or "-", n)
        times[key, m["impl"]].append(b["real_time"] * scale / n)
    rows = defaultdict(dict)
    for (key, impl), v in times.items():
        rows[key][impl] = statistics.median(v)

    cpus = ctx.get("num_cpus")
    mhz = ctx.get("mhz_per_cpu")
    print(f"Machine: {cpu_model() or ctx.get('host_name', '?')}, {cpus} CPUs at {mhz} MHz; "
          f"load average at start {ctx.get('load_avg', '?')}")
    print(f"Compiler: {ctx.get('quatregion_compiler', '?')}; flags: {ctx.get('quatregion_flags', '?')}; "
          f"batch SIMD level: {ctx.get('quatregion_simd_level', '?')}; "
          f"{'medians of ' + str(max(b.get('repetitions', 0) for b in data['benchmarks'])) + ' repetitions' if have_median else 'single runs'}; "
          f"run {ctx.get('date', '?')}")
    print()
    print("| conversion | type | sequence | N | eigen ns | scalar ns | fastmath ns | batch ns | eigen/batch | scalar/batch | fastmath/batch | xyzw ns | xyzw/batch | mt ns | batch/mt | avx2 ns |")
    print("|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    order = {"quat2euler": 0, "euler2quat": 1, "quat2matrix": 2, "matrix2quat": 3}

    def fmt(x):
        return f"{x:.2f}" if x is not None else ""

    def ratio(a, b):
        return f"{a / b:.1f}x" if a is not None and b else ""

    def ratio2(a, b):
        return f"{a / b:.2f}" if a is not None and b else ""

    for key in sorted((k for k in rows if k[0] != "rotate"), key=lambda k: (order.get(k[0], 9), k[1], k[3], k[2])):
        r = rows[key]
        e, s, fm, bt, xy, mt, a2 = (r.get(i) for i in ("eigen", "scalar", "fastmath", "batch", "batch_xyzw", "batch_mt", "batch_avx2"))
        print(f"| {key[0]} | {key[1]} | {key[2]} | {key[3]} | {fmt(e)} | {fmt(s)} | {fmt(fm)} | {fmt(bt)} | "
              f"{ratio(e, bt)} | {ratio(s, bt)} | {ratio(fm, bt)} | {fmt(xy)} | {ratio2(xy, bt)} | {fmt(mt)} | {ratio2(bt, mt)} | {fmt(a2)} |")
    floor = sorted((k for k in rows if "copy" in rows[k]), key=lambda k: (order.get(k[0], 9), k[1], k[3]))
    if floor:
        print()
        print("| memory floor | type | N | copy ns | batch ns | eigen ns | copy/batch | eigen/copy (the most any kernel can be ahead of Eigen) |")
        print("|---|---|---:|---:|---:|---:|---:|---:|")
        for key in floor:
            r = rows[key]
            cp, bt, e = r.get("copy"), r.get("batch"), r.get("eigen")
            name = key[0]
            if name == "rotate":  # one rotation: Eigen's best route (q * v or R * V)
                e = min((x for x in (r.get("eigen"), r.get("eigen_matrix")) if x is not None), default=None)
                name = "rotate (one q)"
            print(f"| {name} | {key[1]} | {key[3]} | {fmt(cp)} | {fmt(bt)} | {fmt(e)} | {ratio2(cp, bt)} | {ratio(e, cp)} |")
    rot = {k: v for k, v in rows.items() if k[0] == "rotate"}
    if rot:
        print()
        print("| rotate | type | N | scalar ns | eigen q*v ns | eigen R*V ns | batch ns | best eigen/batch | scalar_each ns | eigen_each ns | batch_each ns | eigen_each/batch_each | eigen/scalar |")
        print("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
        for key in sorted(rot, key=lambda k: (k[1], k[3])):
            r = rot[key]
            sc, eq, em, bt, se, ee, be = (r.get(i) for i in ("scalar", "eigen", "eigen_matrix", "batch", "scalar_each", "eigen_each", "batch_each"))
            best = min(x for x in (eq, em) if x is not None) if (eq or em) else None
            print(f"| vectors | {key[1]} | {key[3]} | {fmt(sc)} | {fmt(eq)} | {fmt(em)} | {fmt(bt)} | {ratio(best, bt)} | "
                  f"{fmt(se)} | {fmt(ee)} | {fmt(be)} | {ratio(ee, be)} | {ratio2(eq, sc)} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
