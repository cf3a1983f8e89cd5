# SPDX-License-Identifier: MIT
"""Plots a stored point set, its periodogram and its radial spectrum as one PNG.

Run through scripts/plot, which provides the Python packages. The spectrum
comes from `fpo spectrum` (which also records its summary in the store).
"""
import argparse
import csv
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import OpenEXR  # noqa: E402


def run(command):
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"plot: {' '.join(command[:2])} failed: {result.stderr.strip()}")
    return result.stdout


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fpo", required=True, help="the fpo executable")
    parser.add_argument("--store", required=True)
    parser.add_argument("--method", default="fpo-global")
    parser.add_argument("--n", type=int, required=True)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--size", type=int, default=128, help="spectrum size S (even)")
    parser.add_argument("--out", required=True, help="PNG file to write")
    args = parser.parse_args()

    text = run([args.fpo, "export", "--store", args.store, "--n", str(args.n), "--stored-seed", str(args.seed),
                "--method", args.method])
    points = np.array([[float(v) for v in line.split()] for line in text.splitlines()])

    with tempfile.TemporaryDirectory() as work:
        exr = os.path.join(work, "spectrum.exr")
        run([args.fpo, "spectrum", "--store", args.store, "--method", args.method, "--n", str(args.n),
             "--seeds", str(args.seed), "--size", str(args.size), "--out", exr])
        with OpenEXR.File(exr) as image:
            power = np.array(image.channels()["Y"].pixels, dtype=np.float64)
        with open(os.path.join(work, "spectrum.csv")) as rings_file:
            rings = [row for row in csv.DictReader(rings_file)]

    figure, (left, middle, right) = plt.subplots(1, 3, figsize=(15, 5))
    left.scatter(points[:, 0], points[:, 1], s=max(0.5, 2000 / len(points)), color="black")
    left.set(xlim=(0, 1), ylim=(0, 1), aspect="equal", title=f"{args.method}, n = {args.n}, seed {args.seed}")

    half = args.size / 2 / np.sqrt(args.n)
    shown = np.log10(np.maximum(power, 1e-3))
    middle.imshow(shown, cmap="gray", origin="lower", extent=(-half, half, -half, half), vmin=-2, vmax=1)
    middle.set(title="periodogram, log10 P(k)", xlabel="k_x / sqrt(n)", ylabel="k_y / sqrt(n)")

    frequency = [float(r["frequency"]) for r in rings[1:]]
    raps = [float(r["raps"]) for r in rings[1:]]
    right.plot(frequency, raps, color="black")
    right.axhline(1.0, color="gray", linewidth=0.5)
    right.set(title="radially averaged power spectrum", xlabel="|k| / sqrt(n)", ylabel="RAPS", ylim=(0, None))

    figure.tight_layout()
    figure.savefig(args.out, dpi=100)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
