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
"""
import os
import sys
import time

import h5py

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy_po_moesp  # noqa: E402  (beside this file)


def first_length(dataset):
    with h5py.File(dataset, "r") as f:
        return f["experiments"][sorted(f["experiments"], key=int)[0]]["y"].shape[0]


def main(argv):
    mode, dataset, model, order, block_rows = argv[1:6]
    if mode == "fail-always":
        print("peer_impl: fail-always: no model, on purpose", file=sys.stderr)
        sys.exit(4)
    if mode == "slow-on-samples" and first_length(dataset) == int(argv[6]):
        time.sleep(3600)
    if mode not in ("slow-on-samples", "own-status"):
        raise SystemExit(f"peer_impl: unknown mode {mode}")
    numpy_po_moesp.main(["numpy_po_moesp.py", dataset, model, order, block_rows])
    if mode == "own-status":
        with h5py.File(model, "r+") as f:
            f["model"].attrs["status"] = "ill-conditioned"
            f["model"].attrs["message"] = "peer: cond 3.2e13"
            f.attrs["seconds"] = 0.125


if __name__ == "__main__":
    main(sys.argv)
