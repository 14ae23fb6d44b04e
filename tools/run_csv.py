# SPDX-License-Identifier: MIT
# A run's CSV output (probes.csv, vessel.csv, cells.csv, ...): '#' comment lines, one header row,
# numeric rows. read() returns {column name: numpy array}.
import numpy as np


def read(path):
    with open(path) as f:
        lines = [line for line in f if not line.startswith("#")]
    names = lines[0].strip().split(",")
    data = np.array([[float(v) for v in line.split(",")] for line in lines[1:] if line.strip()])
    return {n: data[:, k] for k, n in enumerate(names)}
