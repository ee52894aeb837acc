#!/usr/bin/python3
"""A small, independent multi-dataset PO-MOESP in numpy: an external implementation for
`locoid suite --impl` (protocol: DESIGN.md section 4, docs/suite.md).

    numpy_po_moesp.py DATASET MODEL ORDER BLOCK_ROWS

Reads the locoid dataset file DATASET (h5py), identifies (A, B, C, D) and one x0 per experiment,
and writes the locoid model file MODEL. ORDER 0 picks the order at the largest gap of the log
singular values. It shares no code with locoid: the R factor is numpy's QR of the experiments'
Hankel columns side by side, A and C come from the shift invariance of Gamma_s, and B, D and
every x0 from one joint least-squares problem over all records.
"""
import sys
import time

import h5py
import numpy as np


def read_dataset(path):
    with h5py.File(path, "r") as f:
        if f.attrs.get("format") != "locoid-dataset":
            raise SystemExit(f"{path}: not a locoid dataset file")
        group = f["experiments"]
        names = sorted(group, key=int)
        return [(group[k]["u"][()], group[k]["y"][()]) for k in names]


def hankel(signal, s, columns):
    """Block Hankel matrix of s block rows: row block i holds samples i .. i + columns - 1."""
    return np.vstack([signal[i:i + columns].T for i in range(s)])


def r_factor(experiments, s):
    """Lower-triangular L of [U_f; U_p; Y_p; Y_f] = L Q^T, experiments side by side."""
    blocks = []
    for u, y in experiments:
        k = len(y) - 2 * s + 1
        up, uf = hankel(u, s, k), hankel(u[s:], s, k)
        yp, yf = hankel(y, s, k), hankel(y[s:], s, k)
        blocks.append(np.vstack([uf, up, yp, yf]))
    stacked = np.hstack(blocks)
    r = np.linalg.qr(stacked.T, mode="r")
    return r.T


def identify_ac(experiments, n, s):
    m, p = experiments[0][0].shape[1], experiments[0][1].shape[1]
    L = r_factor(experiments, s)
    i1, i2 = m * s, m * s + (m + p) * s
    L32 = L[i2:, i1:i2]
    U, sv, _ = np.linalg.svd(L32)
    if n == 0:
        logs = np.log10(np.maximum(sv, sv[0] * 1e-300))
        n = int(np.argmax(logs[:-1] - logs[1:])) + 1
        n = min(n, s - 1)
    gamma = U[:, :n] * np.sqrt(sv[:n])
    C = gamma[:p]
    A = np.linalg.lstsq(gamma[:-p], gamma[p:], rcond=None)[0]
    return A, C, sv, n


def identify_bd_x0(experiments, A, C):
    """Joint least squares: y_j(t) = C A^t x0_j + sum_k C A^(t-1-k) B u_j(k) + D u_j(t)."""
    n, p = A.shape[0], C.shape[0]
    m = experiments[0][0].shape[1]
    K = len(experiments)
    rows, targets = [], []
    for j, (u, y) in enumerate(experiments):
        N = len(y)
        # Response of y to each entry of B: the states of x+ = A x + e_i u_l, stacked n x (n m).
        x = np.zeros((n, n * m))
        b_columns = np.zeros((N, p, n * m))
        free = np.zeros((N, p, n))
        power = np.eye(n)
        for t in range(N):
            b_columns[t] = C @ x
            free[t] = C @ power
            power = A @ power
            # x(t+1) = A x(t) + (d/dB) B u(t): column (i, l) gets e_i u_l(t).
            x = A @ x
            for l in range(m):
                x[:, l * n:(l + 1) * n] += np.eye(n) * u[t, l]
        d_columns = np.einsum("tl,pq->tpql", u, np.eye(p)).reshape(N, p, p * m)
        x0_columns = np.zeros((N, p, n * K))
        x0_columns[:, :, j * n:(j + 1) * n] = free
        rows.append(np.concatenate([b_columns, d_columns, x0_columns], axis=2).reshape(N * p, -1))
        targets.append(y.reshape(N * p))
    theta = np.linalg.lstsq(np.vstack(rows), np.concatenate(targets), rcond=None)[0]
    # B column (i, l) -> B[i, l]; D column (q, l) -> D[q, l].
    B = theta[:n * m].reshape(m, n).T
    D = theta[n * m:n * m + p * m].reshape(p, m)
    x0 = [theta[n * m + p * m + j * n:n * m + p * m + (j + 1) * n] for j in range(K)]
    return B, D, x0


def write_model(path, A, B, C, D, x0, sv, seconds, n, s):
    with h5py.File(path, "w") as f:
        f.attrs["format"] = "locoid-model"
        f.attrs["version"] = 1
        f.attrs["implementation"] = "numpy_po_moesp"
        f.attrs["seconds"] = seconds
        g = f.create_group("model")
        for name, value in (("A", A), ("B", B), ("C", C), ("D", D)):
            g[name] = value
        xg = g.create_group("x0")
        for j, x in enumerate(x0):
            xg[f"{j:03d}"] = x
        g["singular_values"] = sv
        g.attrs["order"] = n
        g.attrs["block_rows"] = s


def main(argv):
    if len(argv) != 5:
        raise SystemExit("usage: numpy_po_moesp.py DATASET MODEL ORDER BLOCK_ROWS")
    dataset, model, order, s = argv[1], argv[2], int(argv[3]), int(argv[4])
    start = time.perf_counter()
    experiments = read_dataset(dataset)
    A, C, sv, n = identify_ac(experiments, order, s)
    B, D, x0 = identify_bd_x0(experiments, A, C)
    write_model(model, A, B, C, D, x0, sv, time.perf_counter() - start, n, s)
    print(f"numpy_po_moesp: n = {n}, s = {s}, {len(experiments)} experiments", file=sys.stderr)


if __name__ == "__main__":
    main(sys.argv)
