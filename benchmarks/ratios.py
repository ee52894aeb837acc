#!/usr/bin/env python3
"""The performance targets (benchmarks/README.md) as ratios from ONE locoid_benchmarks JSON
file (same run, same load).

usage: benchmarks/ratios.py reports/bench/<host>-<date>.json
Prints one line per target: the two measured times (or rates), their ratio, the target, and
whether it is met. Missing benchmarks (filtered out, or LOCOID_BENCH_FULL unset) are reported
as "not measured". Never used by tests: timings are not asserted anywhere.
"""
import json
import re
import sys


def load(path):
    with open(path) as f:
        doc = json.load(f)
    runs = {}
    for b in doc["benchmarks"]:
        if b.get("run_type", "iteration") != "iteration":
            continue
        runs[re.sub(r"(/iterations:\d+)?/real_time$", "", b["name"])] = b
    return doc.get("context", {}), runs


def seconds(b):
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[b.get("time_unit", "ns")]
    return b["real_time"] * scale


def main():
    context, runs = load(sys.argv[1])
    print(f"OPENBLAS_NUM_THREADS={context.get('OPENBLAS_NUM_THREADS')}  "
          f"load1 start={context.get('load1_at_start')}  "
          f"DGEMM startup={context.get('dgemm_gflops_startup')} GFLOP/s")

    def ok(b):
        return b is not None and not b.get("error_occurred", False)

    def speedup(label, fast, slow, target):
        f, s = runs.get(fast), runs.get(slow)
        if not (ok(f) and ok(s)):
            why = s.get("error_message") if s is not None and s.get("error_occurred") else ""
            print(f"{label}: not measured {why}")
            return
        ratio = seconds(s) / seconds(f)
        verdict = "met" if ratio >= target else "MISSED"
        print(f"{label}: {seconds(s):.3f} s / {seconds(f):.3f} s = {ratio:.2f}x "
              f"(target >= {target:.1f}x: {verdict})")

    case = "BM_identify/slicot_case"
    for strategy in ("qr", "stream", "gram", "auto"):
        for threads in (1, 2):
            ours = f"rfactor:{strategy}/threads:{threads}"
            speedup(f"identify exact {ours} vs SLICOT ALG=Q exact",
                    f"{case}/exact/{ours}", "BM_slicot/slicot_case/exact/alg:Q", 20)
            speedup(f"identify 30dB {ours} vs SLICOT ALG=Q 30dB",
                    f"{case}/30dB/{ours}", "BM_slicot/slicot_case/30dB/alg:Q", 20)
            speedup(f"identify 30dB {ours} vs SLICOT ALG=C 30dB",
                    f"{case}/30dB/{ours}", "BM_slicot/slicot_case/30dB/alg:C", 3)
    exact_c = runs.get("BM_slicot/slicot_case/exact/alg:C")
    if exact_c is not None and exact_c.get("error_occurred"):
        print(f"SLICOT ALG=C exact: {exact_c.get('error_message')}")

    # dense qr vs DGEQRF, same K x r shape.
    for name, b in sorted(runs.items()):
        m = re.match(r"BM_r_factor/qr/(N:\d+/s:\d+/p:\d+)/threads:1$", name)
        ref = runs.get(f"BM_dgeqrf/{m.group(1)}") if m else None
        if m and ok(b) and ok(ref):
            frac = b["GFLOP/s"] / ref["GFLOP/s"]
            verdict = "met" if frac >= 0.8 else "MISSED"
            print(f"qr/{m.group(1)}: {b['GFLOP/s'] / 1e0:.2f} vs DGEQRF {ref['GFLOP/s']:.2f} "
                  f"GFLOP/s = {100 * frac:.0f}% (target >= 80%: {verdict})")

    for threads in (1, 2):
      for N in (1000000, 10000000):
        b = runs.get(f"BM_r_factor_stream_memory/N:{N}/s:20/p:24/threads:{threads}")
        if ok(b):
            extra = b["peak_extra_MiB"]
            verdict = "met" if extra < 1024 else "MISSED"
            print(f"stream N={N} threads:{threads}: peak {extra:.1f} MiB above the input "
                  f"({b['input_MiB']:.0f} MiB input; dense qr would need "
                  f"{b['qr_would_need_GiB']:.1f} GiB) (target < 1024 MiB: {verdict})")
        else:
            print(f"stream N={N} threads:{threads}: not measured (LOCOID_BENCH_FULL=1)")

    for strategy in ("qr", "auto"):
      for threads in (1, 2):
        ours = f"rfactor:{strategy}/threads:{threads}"
        b = runs.get(f"BM_workload/seven_models/30dB/{ours}")
        if ok(b):
            t = seconds(b)
            verdict = "met" if t < 0.3 else "MISSED"
            print(f"workload {ours}: {t:.3f} s (target < 0.3 s: {verdict})")
        for alg in ("Q", "C"):
            speedup(f"workload {ours} vs SLICOT ALG={alg}",
                    f"BM_workload/seven_models/30dB/{ours}",
                    f"BM_slicot_workload/seven_models/30dB/alg:{alg}",
                    13.7 / 0.3 if alg == "Q" else 2.0 / 0.3)


if __name__ == "__main__":
    main()
