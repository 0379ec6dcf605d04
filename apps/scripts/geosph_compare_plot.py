#!/usr/bin/env python3
"""geosph compare's overlay plots: compare_<probe>.png, one line per variant, from compare_probes.csv.

usage: geosph_compare_plot.py DIR
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(out):
    with open(os.path.join(out, "compare_probes.csv")) as f:
        rows = list(csv.reader(f))
    probes = rows[0][2:]
    series = {}
    for r in rows[1:]:
        series.setdefault(r[0], []).append([float(x) for x in r[1:]])
    labels = {}
    table = os.path.join(out, "compare.csv")
    if os.path.exists(table):
        with open(table) as f:
            t = list(csv.reader(f))
        varied = t[0][1:t[0].index("status")]
        for r in t[1:]:
            labels[r[0]] = ", ".join(f"{k}={v}" for k, v in zip(varied, r[1:1 + len(varied)]))
    for k, probe in enumerate(probes):
        fig, ax = plt.subplots(figsize=(7, 4))
        for variant, data in series.items():
            ax.plot([d[0] for d in data], [d[k + 1] for d in data], label=labels.get(variant, variant))
        ax.set_xlabel("t (s)")
        ax.set_ylabel(probe)
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(out, f"compare_{probe}.png"), dpi=120)
        plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
