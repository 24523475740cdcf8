#!/usr/bin/python3
"""A gyroid solid as a uint8 volume: a lattice of genus in the thousands, as 3D-printing
infills and porous scans have.

usage: gen_gyroid.py N PERIODS OUT.raw [--threshold T]

Samples sin x cos y + sin y cos z + sin z cos x over PERIODS periods (2 pi each) along
every axis at N^3 points; 255 where the value is > T (default 0.3: the solid), else 0.
Raw, x fastest, one byte per voxel: read it with
  htloops loops OUT.raw --dims N N N --type uint8 --iso 128
"""
import argparse

import numpy as np


def gyroid(n, periods, threshold):
    t = np.linspace(0, 2 * np.pi * periods, n, dtype=np.float32)
    out = np.empty((n, n, n), dtype=np.uint8)  # indexed [z, y, x]: x fastest on disk
    x = t[None, :]
    y = t[:, None]
    for k in range(n):  # one z slice at a time: the 200^3 grid in float32 would take 100 MB a term
        z = t[k]
        f = np.sin(x) * np.cos(y) + np.sin(y) * np.cos(z) + np.sin(z) * np.cos(x)
        out[k] = np.where(f > threshold, 255, 0)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("n", type=int)
    ap.add_argument("periods", type=float)
    ap.add_argument("out")
    ap.add_argument("--threshold", type=float, default=0.3)
    a = ap.parse_args()
    gyroid(a.n, a.periods, a.threshold).tofile(a.out)


if __name__ == "__main__":
    main()
