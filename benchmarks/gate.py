#!/usr/bin/env python3
"""The CI performance gate (docs/scale.md, "The performance gate").

Runs a short locoid_benchmarks set (about a minute on 2 cores), computes figures that do not
depend on the machine's speed, and compares them with a committed baseline under stated
tolerances. Absolute times are printed beside the figures and never judged.

Figures (each from ONE run, so a loaded or slower machine moves both sides of every ratio):
  speedup_vs_slicot_Q, speedup_vs_slicot_C  SLICOT IB01AD/BD/CD CPU time / identify()'s
                                            (SLICOT case, 30 dB, 1 BLAS thread); higher is better
  correlations_frac_dgemm                   the lagged correlations' rate, 2 K (m+p) r flops over
                                            identify()'s hankel_s, / BM_dgemm's rate in the run
  share_<stage>                             identify()'s stage seconds / its total
  peak_extra_MiB                            identify()'s peak memory above the input data
  and for single records of the DaISy kind (BM_small_record/..., small_record_benchmark.cpp):
  speedup_vs_slicot_Q, speedup_vs_slicot_C  SLICOT's CPU time / locoid's on the same record
  and for the noise-free SLICOT case (BM_identify/slicot_case/exact/rfactor:qr, the rank-dropping
  QR fold of r_factor.cpp; ALG = C fails there):
  speedup_vs_slicot_Q                       SLICOT ALG = Q's CPU time / identify()'s

usage: benchmarks/gate.py --exe build/benchmarks/locoid_benchmarks
                          [--baseline reports/bench/gate_baseline.json] [--update]
                          [--force-rfactor qr]   # a deliberately slowed stage (must fail)
                          [--json-out run.json]  # keep the benchmark JSON
Exit status: 0 all figures within tolerance, 1 a regression (each named: benchmark, figure,
baseline and measured values, the bound), 2 a benchmark missing or failed.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

IDENTIFY = "BM_identify/slicot_case/30dB/rfactor:auto/threads:1"
SLICOT = {"Q": "BM_slicot/slicot_case/30dB/alg:Q", "C": "BM_slicot/slicot_case/30dB/alg:C"}
EXACT = "BM_identify/slicot_case/exact/rfactor:qr/threads:1"
SLICOT_EXACT = "BM_slicot/slicot_case/exact/alg:Q"
DGEMM = "BM_dgemm/n:2000"
# Single records: the smallest (where fixed cost shows), the 534-sample SISO record, and
# the CD player's and the exchanger's sizes (where the arithmetic dominates).
SMALL_RECORDS = ["BM_small_record/N:38/m:5/p:2/s:2", "BM_small_record/N:534/m:1/p:1/s:20",
                 "BM_small_record/N:2048/m:2/p:2/s:15", "BM_small_record/N:4000/m:1/p:1/s:20"]
SMALL_IMPLS = {"locoid": "/impl:locoid", "Q": "/impl:slicot_Q", "C": "/impl:slicot_C"}
FILTER = "^(%s)/real_time$" % "|".join(
    [IDENTIFY, SLICOT["Q"], SLICOT["C"], DGEMM, EXACT, SLICOT_EXACT] +
    [r + impl for r in SMALL_RECORDS for impl in SMALL_IMPLS.values()])
# The SLICOT case: K = 10 experiments of N = 1000, s = 20, m = 3, p = 24.
K, Q_CHANNELS, R_ROWS = 10 * (1000 - 2 * 20 + 1), 27, 2 * 20 * 27
STAGES = ["hankel", "rfactor", "svd", "ac", "bd", "stability"]

# Tolerances. Ratios of two timings of one run scattered, over 5 runs in one session on a shared
# 2-core machine at load 5-11: speed-up against ALG = Q 12.9-16.8, against ALG = C 1.8-3.9 as wall
# times but 3.0-3.1 as CPU times (hence CPU times below), correlations / DGEMM 0.33-0.75 (wall
# clock on both sides). A real regression of the kind the gate is for (a stage falling back to
# dense QR, a lost BLAS-3 kernel) moves them by 2x or more. Shares move less than ratios (both
# sides are identify()'s own stages).
RELATIVE_DROP = 0.35  # higher-is-better ratios: fail below baseline * (1 - 0.35)
SHARE_RISE = 0.15     # a stage's share of identify(): fail above baseline + 0.15
MEMORY_RISE = 1.5     # peak memory: fail above baseline * 1.5 + 8 MiB
MEMORY_SLACK_MIB = 8.0


def run(exe, force_rfactor, repetitions, keep):
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    if force_rfactor:
        env["LOCOID_BENCH_FORCE_RFACTOR"] = force_rfactor
    if keep:
        out = keep
    else:
        with tempfile.NamedTemporaryFile(suffix=".json", delete=False) as f:
            out = f.name
    cmd = [exe, "--benchmark_filter=" + FILTER, "--benchmark_out=" + out,
           "--benchmark_out_format=json", "--benchmark_repetitions=%d" % repetitions,
           "--benchmark_report_aggregates_only=true"]
    print("gate: " + " ".join(cmd), flush=True)
    subprocess.run(cmd, env=env, check=True, stdout=subprocess.DEVNULL)
    with open(out) as f:
        doc = json.load(f)
    if not keep:
        os.unlink(out)
    return doc


def medians(doc):
    runs = {}
    for b in doc["benchmarks"]:
        if b.get("aggregate_name") == "median":
            runs[b["run_name"].replace("/real_time", "")] = b
    return runs


def seconds(b, clock="real_time"):
    return b[clock] * {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[b["time_unit"]]


def figures(runs):
    missing = [n for n in [IDENTIFY, DGEMM, EXACT, SLICOT_EXACT] + list(SLICOT.values())
               if n not in runs]
    if missing:
        sys.exit("gate: benchmark(s) missing from the run: " + ", ".join(missing))
    ident = runs[IDENTIFY]
    if ident.get("status_ok", 1) != 1:
        sys.exit("gate: %s: identify() did not succeed" % IDENTIFY)
    out = {}
    # CPU time, not wall time: every benchmark here runs on one thread (one BLAS thread, identify
    # threads = 1), so CPU time is its work, while wall time also counts the other jobs on a
    # shared machine (compare.py on two runs at load 5-6: SLICOT C wall 2173 vs 3454 ms, CPU 482
    # vs 484 ms).
    for alg, name in SLICOT.items():
        out["speedup_vs_slicot_" + alg] = seconds(runs[name], "cpu_time") / seconds(ident, "cpu_time")
    dgemm_rate = runs[DGEMM]["GFLOP/s"]
    # A forced qr or stream R factor computes no correlations (hankel_s 0): a rate of 0.
    out["correlations_frac_dgemm"] = (2.0 * K * Q_CHANNELS * R_ROWS / ident["hankel_s"] / 1e9 /
                                      dgemm_rate if ident["hankel_s"] > 0 else 0.0)
    for stage in STAGES:
        out["share_" + stage] = ident[stage + "_s"] / ident["total_s"]
    out["peak_extra_MiB"] = ident["peak_extra_MiB"]
    small, small_times = {}, {}
    for record in SMALL_RECORDS:
        names = {k: record + v for k, v in SMALL_IMPLS.items()}
        absent = [n for n in names.values() if n not in runs]
        if absent:
            sys.exit("gate: benchmark(s) missing from the run: " + ", ".join(absent))
        ours = seconds(runs[names["locoid"]], "cpu_time")
        small[record] = {"speedup_vs_slicot_" + alg: seconds(runs[names[alg]], "cpu_time") / ours
                         for alg in ("Q", "C")}
        small_times[record.replace("BM_small_record/", "") + " locoid_cpu_ms"] = 1e3 * ours
    times = {"identify_ms": 1e3 * seconds(ident), "identify_cpu_ms": 1e3 * seconds(ident, "cpu_time"),
             "dgemm_GFLOP/s": dgemm_rate,
             "load1": ident.get("load1", -1)}
    for alg, name in SLICOT.items():
        times["slicot_%s_ms" % alg] = 1e3 * seconds(runs[name])
        times["slicot_%s_cpu_ms" % alg] = 1e3 * seconds(runs[name], "cpu_time")
    for stage in STAGES:
        times[stage + "_ms"] = 1e3 * ident[stage + "_s"]
    times.update(small_times)
    exact = runs[EXACT]
    if exact.get("status_ok", 1) != 1:
        sys.exit("gate: %s: identify() did not succeed" % EXACT)
    exact_figures = {"speedup_vs_slicot_Q": seconds(runs[SLICOT_EXACT], "cpu_time") /
                     seconds(exact, "cpu_time")}
    times["exact_identify_cpu_ms"] = 1e3 * seconds(exact, "cpu_time")
    times["exact_slicot_Q_cpu_ms"] = 1e3 * seconds(runs[SLICOT_EXACT], "cpu_time")
    return {IDENTIFY: out, EXACT: exact_figures, **small}, times


def bound(name, base):
    """(the limit, 'min' or 'max') that `name` must respect against its baseline value."""
    if name.startswith("share_"):
        return base + SHARE_RISE, "max"
    if name == "peak_extra_MiB":
        return base * MEMORY_RISE + MEMORY_SLACK_MIB, "max"
    return base * (1 - RELATIVE_DROP), "min"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--exe", required=True)
    ap.add_argument("--baseline", default="reports/bench/gate_baseline.json")
    ap.add_argument("--update", action="store_true", help="write the measured figures as the baseline")
    ap.add_argument("--force-rfactor", choices=["qr", "stream", "gram"],
                    help="run identify() with this R factor (a deliberately slowed stage)")
    ap.add_argument("--repetitions", type=int, default=3)
    ap.add_argument("--json-out", help="keep the Google Benchmark JSON of the run here "
                    "(for compare.py or a CI artifact)")
    a = ap.parse_args()
    doc = run(a.exe, a.force_rfactor, a.repetitions, a.json_out)
    now, times = figures(medians(doc))
    ctx = doc.get("context", {})
    print("gate: host %s, %s CPUs, load1 %s at the start, %.2f after identify (absolute times, "
          "shown, never judged):" % (ctx.get("host_name"), ctx.get("num_cpus"),
                                     ctx.get("load1_at_start"), times.pop("load1")))
    print("      " + ", ".join("%s %.1f" % kv for kv in times.items()))
    if a.update:
        with open(a.baseline, "w") as f:
            json.dump({"benchmarks": now, "note": "benchmarks/gate.py --update; "
                       "median of %d repetitions, host %s" % (a.repetitions, ctx.get("host_name"))},
                      f, indent=2, sort_keys=True)
            f.write("\n")
        print("gate: baseline written to " + a.baseline)
        return 0
    with open(a.baseline) as f:
        baseline = json.load(f)["benchmarks"]
    failures = 0
    for bench, figures_now in now.items():
        if bench not in baseline:
            sys.exit("gate: %s has no baseline in %s (hint: benchmarks/gate.py --update)"
                     % (bench, a.baseline))
        base = baseline[bench]
        print(bench)
        print("  %-26s %10s %10s %10s  %s" % ("figure", "baseline", "now", "bound", "verdict"))
        for name, value in figures_now.items():
            limit, kind = bound(name, base[name])
            bad = value < limit if kind == "min" else value > limit
            failures += bad
            print("  %-26s %10.3f %10.3f %s%9.3f  %s" % (name, base[name], value,
                  ">" if kind == "min" else "<", limit, "REGRESSION" if bad else "ok"))
            if bad:
                print("gate: REGRESSION %s: %s = %.3f, baseline %.3f (allowed %s %.3f)"
                      % (bench, name, value, base[name], ">=" if kind == "min" else "<=", limit),
                      file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
