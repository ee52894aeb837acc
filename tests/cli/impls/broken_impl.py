#!/usr/bin/python3
"""A deliberately broken external implementation, for tests/cli/external_impl.sh: what it does
wrong is chosen by its first argument, so that one script covers every way the suite must
survive.

    broken_impl.py MODE DATASET MODEL ORDER BLOCK_ROWS

MODE: exit (prints to stderr, exits 3), crash (SIGSEGV), hang (sleeps past the time limit),
nomodel (exits 0, writes nothing), garbage (writes a file that is not HDF5), wrongshape (a valid
model file whose C has one row too many).
"""
import os
import signal
import sys
import time

import h5py
import numpy as np


def main(argv):
    mode, dataset, model = argv[1], argv[2], argv[3]
    order = int(argv[4])
    if mode == "exit":
        print("broken_impl: giving up on purpose", file=sys.stderr)
        sys.exit(3)
    if mode == "crash":
        os.kill(os.getpid(), signal.SIGSEGV)
    if mode == "hang":
        time.sleep(3600)
    if mode == "nomodel":
        return
    if mode == "garbage":
        with open(model, "w") as f:
            f.write("this is not an HDF5 file\n")
        return
    if mode == "wrongshape":
        with h5py.File(dataset, "r") as f:
            e = f["experiments/000"]
            m, p = e["u"].shape[1], e["y"].shape[1]
        n = max(order, 1)
        with h5py.File(model, "w") as f:
            f.attrs["format"] = "locoid-model"
            f.attrs["version"] = 1
            f.attrs["implementation"] = "broken"
            f.attrs["seconds"] = 0.0
            g = f.create_group("model")
            g["A"] = 0.5 * np.eye(n)
            g["B"] = np.ones((n, m))
            g["C"] = np.ones((p + 1, n))
            g["D"] = np.zeros((p + 1, m))
        return
    raise SystemExit(f"broken_impl: unknown mode {mode}")


if __name__ == "__main__":
    main(sys.argv)
