#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Plots of `fpo render-bench --screen DIR`'s outputs: the radially averaged
power spectra of the error images (DIR/screen-spectrum.csv) and the error
crops (DIR/screen-errors-*.pgm), as PNG files next to them.

Usage: plot_screen.py DIR [--spps 1,4,16]
"""
import argparse
import csv
import glob
import os
import sys
from collections import defaultdict


def read_pgm(path):
    with open(path, "rb") as f:
        data = f.read()
    parts = data.split(b"\n", 3)
    if parts[0] != b"P5":
        raise ValueError(f"{path}: not a binary PGM")
    width, height = (int(v) for v in parts[1].split())
    pixels = parts[3]
    return [[pixels[y * width + x] for x in range(width)] for y in range(height)]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dir")
    parser.add_argument("--spps", default="1,4,16")
    args = parser.parse_args()
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.exit("plot_screen.py: needs matplotlib")
    spectra = defaultdict(lambda: ([], []))
    order = []  # the samplers in the table's order, as the crops are
    with open(os.path.join(args.dir, "screen-spectrum.csv")) as f:
        for row in csv.DictReader(f):
            if row["sampler"] not in order:
                order.append(row["sampler"])
            freq, power = spectra[(row["integrand"], int(row["spp"]), row["sampler"])]
            freq.append(float(row["frequency"]))
            power.append(float(row["power"]))
    integrands = sorted({k[0] for k in spectra})
    spps = [int(v) for v in args.spps.split(",")]
    fig, axes = plt.subplots(len(integrands), len(spps), figsize=(4.3 * len(spps), 3.3 * len(integrands)), squeeze=False)
    for r, integrand in enumerate(integrands):
        for c, spp in enumerate(spps):
            ax = axes[r][c]
            for (name_i, spp_i, sampler), (freq, power) in sorted(spectra.items()):
                if name_i == integrand and spp_i == spp:
                    ax.semilogy(freq[1:], power[1:], label=sampler, linewidth=1)
            ax.set_title(f"{integrand}, {spp} spp", fontsize=9)
            ax.set_xlabel("frequency (cycles / pixel)", fontsize=8)
            if c == 0:
                ax.set_ylabel("radially averaged power", fontsize=8)
            if ax.lines:
                ax.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(os.path.join(args.dir, "screen-spectrum.png"), dpi=90)
    def crop_key(path):
        integrand, _, spp = os.path.basename(path)[len("screen-errors-"):-4].rpartition("-")
        return integrand, int(spp)

    crops = sorted(glob.glob(os.path.join(args.dir, "screen-errors-*.pgm")), key=crop_key)
    if crops:
        fig, axes = plt.subplots(len(crops), 1, figsize=(9, 1.6 * len(crops)), squeeze=False)
        for ax, path in zip(axes[:, 0], crops):
            ax.imshow(read_pgm(path), cmap="gray", vmin=0, vmax=255, interpolation="nearest")
            integrand, spp = crop_key(path)
            ax.set_title(f"{integrand}, {spp} spp: " + " | ".join(order), fontsize=8)
            ax.axis("off")
        fig.tight_layout()
        fig.savefig(os.path.join(args.dir, "screen-errors.png"), dpi=90)
    print(f"wrote {args.dir}/screen-spectrum.png" + (" and screen-errors.png" if crops else ""))


if __name__ == "__main__":
    main()
