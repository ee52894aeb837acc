#!/usr/bin/python3
"""h5py <-> locoid interop test for the HDF5 dataset and model files (docs/file_formats.md).

    hdf5_interop.py dataset --exe HDF5_INTEROP --dir DIR
        h5py writes a dataset file the way another implementation would ((N, m) arrays, /truth,
        float32, gzip, fixed- and variable-length strings, an (N, 0) u); the C++ reader checks it.
    hdf5_interop.py model --exe HDF5_INTEROP --dir DIR
        locoid writes model files; h5py reads them and checks every shape, value and type.

The values follow the formulas in hdf5_interop.cpp. Exit code 0 = pass, 1 = fail, 77 = skipped
(h5py or numpy missing).
"""
import argparse
import os
import subprocess
import sys

try:
    import h5py
    import numpy as np
except ImportError as error:  # ctest maps 77 to "skipped"
    print(f"skipped: {error}")
    sys.exit(77)


def u_value(j, t, k):
    return 1000.0 * j + t + k / 8


def y_value(j, t, k):
    return -(1000.0 * j + t) - k / 4


def samples(formula, j, n_samples, channels):
    """(N, channels) array, one row per sample."""
    t = np.arange(n_samples)[:, None]
    k = np.arange(channels)[None, :]
    return formula(j, t, k).astype(np.float64).reshape(n_samples, channels)


def matrix(which, rows, cols):
    """Entry (i, c) is 100 which + 10 i + c (A = 1, B = 2, C = 3, D = 4)."""
    i = np.arange(rows)[:, None]
    c = np.arange(cols)[None, :]
    return (100.0 * which + 10.0 * i + c) * np.ones((rows, cols))


def write_dataset(path):
    with h5py.File(path, "w") as f:
        f.attrs["format"] = "locoid-dataset"
        f.attrs["version"] = 1
        f.attrs["dt"] = 0.02
        e0 = f.create_group("experiments/000")
        e0["u"] = samples(u_value, 0, 50, 2)
        e0["y"] = samples(y_value, 0, 50, 3)
        e0["x0"] = np.array([0.5, -1.0, 2.0, 0.0])
        e1 = f.create_group("experiments/001")
        e1.create_dataset("u", data=samples(u_value, 1, 40, 2).astype(np.float32),
                          chunks=(10, 2), compression="gzip")
        e1.create_dataset("y", data=samples(y_value, 1, 40, 3), chunks=(8, 3),
                          compression="gzip", shuffle=True)
        truth = f.create_group("truth")
        truth["A"] = matrix(1, 4, 4)
        truth["B"] = matrix(2, 4, 2)
        truth["C"] = matrix(3, 3, 4)
        truth["D"] = matrix(4, 3, 2)
        truth.attrs["seed"] = 42
        truth.attrs["snr_db"] = 30.5
        truth.attrs["generator"] = "h5py ü"
        truth.attrs["label"] = np.bytes_(b"fixed")  # fixed-length ASCII, as MATLAB writes
        truth.attrs["count"] = np.uint32(7)


def write_output_only(path):
    with h5py.File(path, "w") as f:
        f.attrs["format"] = "locoid-dataset"
        f.attrs["version"] = 1
        e0 = f.create_group("experiments/000")
        e0["u"] = np.zeros((30, 0))
        e0["y"] = samples(y_value, 0, 30, 2)


failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print(f"FAILED: {what}", file=sys.stderr)


def check_array(f, path, expected):
    check(path in f, f"{path} exists")
    if path not in f:
        return
    d = f[path]
    check(d.dtype == np.float64, f"{path} is float64 (found {d.dtype})")
    check(d.shape == expected.shape, f"{path} has shape {expected.shape} (found {d.shape})")
    if d.shape == expected.shape:
        check(np.array_equal(d[()], expected), f"{path} values")


def check_header(f, implementation):
    check(isinstance(f.attrs["format"], str) and f.attrs["format"] == "locoid-model",
          "format is the str 'locoid-model'")
    check(isinstance(f.attrs["version"], np.integer) and f.attrs["version"] == 1, "version 1")
    check(f.attrs["implementation"] == implementation, "implementation")
    check(isinstance(f.attrs["seconds"], np.floating) and f.attrs["seconds"] == 0.25, "seconds")


def check_model(path):
    with h5py.File(path, "r") as f:
        check_header(f, "reference")
        check_array(f, "model/A", matrix(1, 3, 3))
        check_array(f, "model/B", matrix(2, 3, 2))
        check_array(f, "model/C", matrix(3, 4, 3))
        check_array(f, "model/D", matrix(4, 4, 2))
        check(sorted(f["model/x0"].keys()) == ["000", "001"], "x0 per experiment")
        check_array(f, "model/x0/000", np.array([1.0, 2.0, 3.0]))
        check_array(f, "model/x0/001", np.array([-1.0, -2.0, -3.0]))
        check_array(f, "model/singular_values", np.array([10.0, 5.0, 1.0, 0.5]))
        check_array(f, "model/operating_point/u_mean", np.array([0.5, 1.5]))
        check_array(f, "model/operating_point/y_mean", np.array([1.0, 2.0, 3.0, 4.0]))
        attrs = f["model"].attrs
        check(isinstance(attrs["order"], np.int64) and attrs["order"] == 3, "order attribute")
        check(attrs["block_rows"] == 8, "block_rows attribute")
        check(isinstance(attrs["condition"], np.float64) and attrs["condition"] == 2.5,
              "condition attribute")
        check(isinstance(attrs["status"], str) and attrs["status"] == "success ✓",
              "status attribute is a str")


def check_output_only_model(path):
    with h5py.File(path, "r") as f:
        check_header(f, "reference")
        check_array(f, "model/A", matrix(1, 3, 3))
        check_array(f, "model/B", np.zeros((3, 0)))
        check_array(f, "model/C", matrix(3, 2, 3))
        check_array(f, "model/D", np.zeros((2, 0)))
        check(len(f["model/x0"]) == 0, "no x0")
        check(f["model/singular_values"].shape == (0,), "empty singular_values")
        check("operating_point" not in f["model"], "no operating point")


def run(exe, mode, path):
    result = subprocess.run([exe, mode, path], capture_output=True, text=True)
    sys.stderr.write(result.stderr)
    check(result.returncode == 0, f"{os.path.basename(exe)} {mode} {path}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("direction", choices=["dataset", "model"])
    parser.add_argument("--exe", required=True, help="the hdf5_interop executable")
    parser.add_argument("--dir", required=True, help="scratch directory")
    args = parser.parse_args()
    os.makedirs(args.dir, exist_ok=True)
    if args.direction == "dataset":
        path = os.path.join(args.dir, "h5py_dataset.h5")
        write_dataset(path)
        run(args.exe, "check-dataset", path)
        path = os.path.join(args.dir, "h5py_output_only.h5")
        write_output_only(path)
        run(args.exe, "check-output-only", path)
    else:
        path = os.path.join(args.dir, "locoid_model.h5")
        run(args.exe, "write-model", path)
        if not failures:
            check_model(path)
        path = os.path.join(args.dir, "locoid_output_only_model.h5")
        run(args.exe, "write-output-only", path)
        if not failures:
            check_output_only_model(path)
    print("FAILED" if failures else "passed", f"({args.direction}, h5py {h5py.__version__})")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
