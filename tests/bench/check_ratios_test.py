#!/usr/bin/env python3
"""bench/check_ratios.py picks its baseline by CPU, then by SIMD level, and fails a fallen ratio.

    tests/bench/check_ratios_test.py SOURCE_DIR

Synthetic quatregion_bench JSON runs (two rows, one ratio each) against a synthetic baseline,
through the script's command line, as .ci/bench.sh calls it. No benchmark runs.
"""
import json
import os
import subprocess
import sys
import tempfile

src = sys.argv[1]
script = os.path.join(src, "bench", "check_ratios.py")
ZEN1 = "AuthenticAMD family 23 model 1"
ZEN3 = "AuthenticAMD family 25 model 1"


def run_json(path, cpu, eigen_ns, batch_ns, level="avx2"):
    rows = [("BM_quat2matrix/eigen/f64/4096", eigen_ns), ("BM_quat2matrix/batch/f64/4096", batch_ns)]
    doc = {
        "context": {"quatregion_simd_level": level, "quatregion_cpu": cpu, "num_cpus": 2},
        "benchmarks": [
            {"name": n + "_median", "run_name": n, "run_type": "aggregate", "aggregate_name": "median",
             "real_time": t * 4096, "time_unit": "ns"}
            for n, t in rows
        ],
    }
    with open(path, "w") as f:
        json.dump(doc, f)


def check(args, want_rc, want_text):
    p = subprocess.run([sys.executable, script, *args], capture_output=True, text=True)
    out = p.stdout + p.stderr
    if p.returncode != want_rc or want_text not in out:
        print(f"FAIL: {args}: rc {p.returncode} (want {want_rc}), want {want_text!r} in:\n{out}")
        sys.exit(1)


with tempfile.TemporaryDirectory() as d:
    base = os.path.join(d, "baseline.json")
    zen1_fast = os.path.join(d, "zen1_fast.json")
    zen1_slow = os.path.join(d, "zen1_slow.json")
    zen3_slow = os.path.join(d, "zen3_slow.json")
    sse2 = os.path.join(d, "sse2.json")
    run_json(zen1_fast, ZEN1, 6.0, 4.0)   # eigen/batch 1.5
    run_json(zen1_slow, ZEN1, 6.0, 6.0)   # 1.0
    run_json(zen3_slow, ZEN3, 6.0, 6.0)   # 1.0
    run_json(sse2, ZEN1, 6.0, 6.0, level="sse2")
    # --write into an empty file: the run's CPU entry, and the level's, since it has none.
    check([zen1_fast, "--write", base], 0, "machines['avx2 " + ZEN1 + "'] and levels['avx2']")
    with open(base) as f:
        doc = json.load(f)
    assert doc["levels"]["avx2"]["ratios"] == {"quat2matrix/f64/-/4096 eigen/batch": 1.5}, doc
    # A level baseline from another CPU (a Zen 3 at 3x): a second --write keeps it.
    doc["levels"]["avx2"]["ratios"]["quat2matrix/f64/-/4096 eigen/batch"] = 3.0
    with open(base, "w") as f:
        json.dump(doc, f)
    check([zen1_fast, "--write", base], 0, "machines['avx2 " + ZEN1 + "'] (bands")
    with open(base) as f:
        assert json.load(f)["levels"]["avx2"]["ratios"]["quat2matrix/f64/-/4096 eigen/batch"] == 3.0
    # The Zen 1 run is held to the Zen 1 entry: 1.5 passes, 1.0 is within the 50 % band of
    # N = 4096, 1.0 against 3.0 (the level's, for a CPU with no entry of its own) is not.
    check([zen1_fast, "--baseline", base], 0, "CPU 'avx2 " + ZEN1 + "'")
    check([zen1_slow, "--baseline", base], 0, "all 1 ratios within the band")
    check([zen3_slow, "--baseline", base], 1, "no baseline for CPU 'avx2 " + ZEN3 + "'")
    check([zen1_slow, "--baseline", base, "--band", "0.2"], 1, "1 ratio(s) fell")
    # A level with no baseline at all is printed, not gated.
    check([sse2, "--baseline", base], 0, "this run is not gated")
print("check_ratios: baseline by CPU, then by level, and the gate: ok")
