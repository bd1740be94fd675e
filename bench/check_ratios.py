#!/usr/bin/env python3
"""Benchmark regression gate on same-run ratios (never absolute times).

    bench/check_ratios.py RUN.json [--baseline bench/baseline_ratios.json] [--band 0.35]
    bench/check_ratios.py RUN.json --write bench/baseline_ratios.json     # refresh on purpose
    bench/check_ratios.py RUN.json [RUN2.json ...] --spread               # measure the noise band

For every row BM_<conversion>/<impl>/<type>[/<seq>]/<N> of a quatregion_bench JSON run (the
`_median` aggregates when there are repetitions), the ratios that say how much the batch path
is worth, each computed inside this one run:
  eigen/batch, scalar/batch          how many times faster batch is than Eigen / the scalar loop
  batch/batch_xyzw                   scalar-last against scalar-first (1.0 = same speed)
  batch/batch_mt                     threaded speed-up
  eigen_matrix/batch, eigen_each/batch_each (BM_rotate: Eigen's best route for one rotation,
                                     and q[i] * v[i])
A ratio fails when it falls below baseline * (1 - band), with one band per N (the baseline's
"bands": cache-resident N = 4096 rows are steadier than DRAM-sized ones). The bands are the
noise of a ratio on the 2-core development machine, measured with --spread over repeated CI
runs (docs/benchmarks.md); absolute times vary 10-30 % between runs there, the ratios less.
Baselines are kept per batch SIMD level (the run's `quatregion_simd_level` context: avx512,
avx2, ...): which ratios a kernel reaches depends on the instruction set far more than on the
noise (an AVX2 quat -> Euler is ~8x Eigen where AVX-512 is ~12x), so a run is compared with
the baseline recorded on its own level. Within a level the CPU matters as much: a Zen 1 core
splits every 256-bit operation in two, so its AVX2 ratios against Eigen are about half of a
Zen 3's (docs/benchmarks.md). So a baseline recorded on the run's own CPU ("machines", keyed
by level and the `quatregion_cpu` context, "<vendor> family <F> model <M>") comes first, then
the level's ("levels"). --write records the run's CPU entry, and the level's too where the
level has none. A level with no baseline is reported and not gated (exit 0), with the command
that records one.
Prints the table (baseline beside current) and exits 1 on a regression, 2 on bad input.
"""
import argparse
import json
import re
import statistics
import sys
from collections import defaultdict

from make_table import cpu_model, cpuinfo  # bench/ is the script's own folder, first on sys.path

NAME = re.compile(r"^BM_(?P<conv>[a-z0-9_]+?)/(?P<impl>[a-z_0-9]+)/(?P<type>f32|f64)(?:/(?P<seq>[A-Za-z]{3}))?/(?P<n>\d+)(?:/real_time)?$")

# (numerator impl, denominator impl, label): ratio = time(numerator) / time(denominator).
PAIRS = [
    ("eigen", "batch", "eigen/batch"),
    ("eigen_matrix", "batch", "eigen_matrix/batch"),
    ("scalar", "batch", "scalar/batch"),
    ("batch", "batch_xyzw", "batch/xyzw"),
    ("batch", "batch_mt", "batch/mt"),
    ("eigen_each", "batch_each", "eigen_each/batch_each"),
]

# Allowed fall of a ratio, by N: the largest falls measured over six CI runs at load 13-16 were
# 43 % (N = 4096) and 68 % (N = 1e6) from the baseline median, docs/benchmarks.md.
# Re-measure on a quiet CI runner (--spread) and tighten.
DEFAULT_BANDS = {"4096": 0.5, "1000000": 0.75, "default": 0.75}


def load_times(path):
    with open(path) as f:
        data = json.load(f)
    have_median = any(b.get("aggregate_name") == "median" for b in data["benchmarks"])
    times = defaultdict(list)
    for b in data["benchmarks"]:
        if have_median and b.get("aggregate_name") != "median":
            continue
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        m = NAME.match(b.get("run_name", b["name"]))
        if not m:
            continue
        n = int(m["n"])
        scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[b.get("time_unit", "ns")]
        key = f"{m['conv']}/{m['type']}/{m['seq'] or '-'}/{n}"
        times[key, m["impl"]].append(b["real_time"] * scale / n)
    rows = defaultdict(dict)
    for (key, impl), v in times.items():
        rows[key][impl] = statistics.median(v)
    return rows, data.get("context", {})


def cpu_of(ctx):
    """The CPU model of the machine that made the run (make_table's reading), else the host name."""
    return cpu_model() or ctx.get("host_name", "?")


def cpu_id(ctx):
    """The run's "<vendor> family <F> model <M>" (bench_main.cpp's context), else this machine's."""
    if ctx.get("quatregion_cpu"):
        return ctx["quatregion_cpu"]
    info = cpuinfo()
    if not info.get("vendor_id"):
        return "unknown"
    return f"{info['vendor_id']} family {info.get('cpu family', '?')} model {info.get('model', '?')}"


def ratios(rows):
    out = {}
    for key, r in rows.items():
        for num, den, label in PAIRS:
            if num in r and den in r and r[den] > 0:
                out[f"{key} {label}"] = r[num] / r[den]
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", help="quatregion_bench JSON output(s)")
    ap.add_argument("--baseline", default="bench/baseline_ratios.json")
    ap.add_argument("--band", type=float, default=None, help="allowed fall (fraction) for every row; default: the baseline's bands")
    ap.add_argument("--write", metavar="FILE", help="write the run's ratios as the new baseline")
    ap.add_argument("--spread", action="store_true", help="print each ratio's spread over the runs")
    args = ap.parse_args()

    loaded = [load_times(p) for p in args.runs]
    runs = [ratios(rows) for rows, _ in loaded]
    ctx = loaded[0][1]  # the machine and SIMD level of the first run
    if not runs[0]:
        print("check_ratios: no ratio rows in the run", file=sys.stderr)
        return 2
    if args.spread:
        worst = 0.0
        print("| ratio | min | median | max | max fall from median |")
        print("|---|---:|---:|---:|---:|")
        for k in sorted(runs[0]):
            v = [r[k] for r in runs if k in r]
            med = statistics.median(v)
            fall = 1 - min(v) / med
            worst = max(worst, fall)
            print(f"| {k} | {min(v):.3f} | {med:.3f} | {max(v):.3f} | {100 * fall:.1f} % |")
        print(f"\nlargest fall of a ratio from its median over {len(runs)} runs: {100 * worst:.1f} %")
        return 0
    current = {k: statistics.median([r[k] for r in runs if k in r]) for k in runs[0]}
    level = ctx.get("quatregion_simd_level", "unknown")
    cpu = cpu_id(ctx)
    machine_key = f"{level} {cpu}"
    if args.write:
        try:
            with open(args.write) as f:
                doc = json.load(f)
        except (OSError, ValueError):
            doc = {}
        bands = DEFAULT_BANDS if args.band is None else {"default": args.band}
        doc["note"] = ("same-run ratios of quatregion_bench (time of the first impl / time of the "
                       "second): one baseline per CPU (machines, keyed by batch SIMD level and "
                       "CPU family/model) where recorded, else per level (levels); refresh on "
                       "purpose with .ci/bench.sh BUILD_DIR --refresh on a machine of that kind")
        doc["bands"] = bands
        entry = {
            "machine": f"{cpu_of(ctx)} ({cpu}), {ctx.get('num_cpus', '?')} CPUs, "
                       f"load {ctx.get('load_avg', '?')}, {ctx.get('date', '?')}",
            "ratios": {k: round(v, 4) for k, v in sorted(current.items())},
        }
        doc.setdefault("machines", {})[machine_key] = entry
        wrote = [f"machines[{machine_key!r}]"]
        if level not in doc.setdefault("levels", {}):
            doc["levels"][level] = entry
            wrote.append(f"levels[{level!r}]")
        with open(args.write, "w") as f:
            json.dump(doc, f, indent=1, sort_keys=False)
            f.write("\n")
        print(f"wrote {len(current)} baseline ratios to {args.write}: {' and '.join(wrote)} "
              f"(bands {bands}; other entries kept)")
        return 0

    with open(args.baseline) as f:
        doc = json.load(f)
    bands = {"default": args.band} if args.band is not None else doc.get("bands", DEFAULT_BANDS)
    base = doc.get("machines", {}).get(machine_key)
    which = f"CPU {machine_key!r}"
    if base is None:
        base = doc.get("levels", {}).get(level)
        which = f"SIMD level {level} (no baseline for CPU {machine_key!r})"
    if base is None:
        print(f"check_ratios: no baseline for batch SIMD level {level!r} in {args.baseline} "
              f"(it has: {', '.join(sorted(doc.get('levels', {}))) or 'none'}); this run is not gated.")
        print("| row | ratio | current |\n|---|---|---:|")
        for k in sorted(current):
            key, label = k.rsplit(" ", 1)
            print(f"| {key} | {label} | {current[k]:.3f} |")
        print("Record this level's baseline on purpose with: .ci/bench.sh BUILD_DIR --refresh")
        return 0

    def band_of(key):
        return float(bands.get(key.rsplit("/", 1)[1], bands.get("default", 0.35)))

    failed = []
    missing = []
    print(f"Ratios (how many times faster the second impl is), baseline {args.baseline}, "
          f"{which} (recorded on {base.get('machine', '?')}); a row fails below baseline x (1 - band), "
          f"noise bands by N: {bands}\n")
    print("| row | ratio | baseline | current | current/baseline | band | |")
    print("|---|---|---:|---:|---:|---:|---|")
    for k, b in sorted(base["ratios"].items()):
        key, label = k.rsplit(" ", 1)
        band = band_of(key)
        c = current.get(k)
        if c is None:
            missing.append(k)
            print(f"| {key} | {label} | {b:.3f} | missing | | | FAIL |")
            continue
        rel = c / b
        bad = rel < 1 - band
        if bad:
            failed.append(k)
        print(f"| {key} | {label} | {b:.3f} | {c:.3f} | {rel:.2f} | {100 * band:.0f} % | {'FAIL' if bad else 'ok'} |")
    print()
    if failed or missing:
        print(f"check_ratios: {len(failed)} ratio(s) fell by more than their band, "
              f"{len(missing)} missing from the run.")
        print("If the change is intended (a deliberate trade, a new baseline machine), refresh the "
              f"baseline of {machine_key!r} on purpose:\n  .ci/bench.sh BUILD_DIR --refresh   (then commit "
              "bench/baseline_ratios.json)")
        return 1
    print(f"check_ratios: all {len(base['ratios'])} ratios within the band. "
          "Refresh on purpose with: .ci/bench.sh BUILD_DIR --refresh")
    return 0


if __name__ == "__main__":
    sys.exit(main())
