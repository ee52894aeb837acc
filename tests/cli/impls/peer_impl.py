#!/usr/bin/python3
"""Foreign implementations that behave in one way on purpose, for tests/cli/suite_judge.sh: each
wraps numpy_po_moesp.py (a correct, independent PO-MOESP) and changes one thing.

    peer_impl.py MODE DATASET MODEL ORDER BLOCK_ROWS [N]

MODE:
  slow-on-samples  identifies like numpy_po_moesp, except that on a dataset whose first
                   experiment has exactly N samples it sleeps for an hour (far past any time
                   limit a test sets, so that the timeout never races the interpreter's start-up)
  own-status       identifies like numpy_po_moesp and writes its own verdict in the model file:
                   /model attributes status = "ill-conditioned", message = "peer: cond 3.2e13"
  fail-always      writes no model and exits 4 on every dataset
  fail-sometimes   exits 4 on a dataset of one experiment (multi-dataset/vs-concatenation's
                   concatenated run, the real-data records), identifies like numpy_po_moesp on
                   the others: some runs of a case error
  other-sv         identifies like numpy_po_moesp, then reports the singular values of another
                   matrix (the outputs' block Hankel matrix, as ERA-type methods do):
                   /model/singular_values replaced, singular_values_of = "output-hankel",
                   method = "hankel-svd (test)", and the stage times seconds_svd, seconds_total
"""
import os
import sys
import time

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy_po_moesp  # noqa: E402  (beside this file)


def first_length(dataset):
    with h5py.File(dataset, "r") as f:
        return f["experiments"][sorted(f["experiments"], key=int)[0]]["y"].shape[0]


def experiment_count(dataset):
    with h5py.File(dataset, "r") as f:
        return len(f["experiments"])


def output_hankel_singular_values(dataset, block_rows):
    """Singular values of the first experiment's output block Hankel matrix (s block rows)."""
    with h5py.File(dataset, "r") as f:
        y = f["experiments"][sorted(f["experiments"], key=int)[0]]["y"][()]
    s = max(1, block_rows)
    columns = y.shape[0] - s + 1
    hankel = np.vstack([y[i:i + columns].T for i in range(s)])
    return np.linalg.svd(hankel, compute_uv=False)


def main(argv):
    mode, dataset, model, order, block_rows = argv[1:6]
    if mode == "fail-always":
        print("peer_impl: fail-always: no model, on purpose", file=sys.stderr)
        sys.exit(4)
    if mode == "slow-on-samples" and first_length(dataset) == int(argv[6]):
        time.sleep(3600)
    if mode == "fail-sometimes" and experiment_count(dataset) == 1:
        print("peer_impl: fail-sometimes: no model for one experiment, on purpose",
              file=sys.stderr)
        sys.exit(4)
    if mode not in ("slow-on-samples", "own-status", "fail-sometimes", "other-sv"):
        raise SystemExit(f"peer_impl: unknown mode {mode}")
    numpy_po_moesp.main(["numpy_po_moesp.py", dataset, model, order, block_rows])
    if mode == "own-status":
        with h5py.File(model, "r+") as f:
            f["model"].attrs["status"] = "ill-conditioned"
            f["model"].attrs["message"] = "peer: cond 3.2e13"
            f.attrs["seconds"] = 0.125
    if mode == "other-sv":
        start = time.perf_counter()
        values = output_hankel_singular_values(dataset, int(block_rows))
        with h5py.File(model, "r+") as f:
            del f["model"]["singular_values"]
            f["model"]["singular_values"] = values
            f["model"].attrs["singular_values_of"] = "output-hankel"
            f["model"].attrs["method"] = "hankel-svd (test)"
            f["model"].attrs["seconds_svd"] = time.perf_counter() - start
            f["model"].attrs["seconds_total"] = float(f.attrs["seconds"])


if __name__ == "__main__":
    main(sys.argv)
