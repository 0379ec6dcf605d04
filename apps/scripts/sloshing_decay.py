#!/usr/bin/env python3
"""U-tube sloshing of the sheet-pile case: the level difference's successive extremes and
their decay, read from probes.csv (columns level_left, level_right).

usage: python3 apps/scripts/sloshing_decay.py OUT_DIR [--dx DX]
"""
import csv
import math
import sys


def main():
    if len(sys.argv) < 2:
        print(__doc__)
        return 2
    out = sys.argv[1]
    dx = float(sys.argv[sys.argv.index("--dx") + 1]) if "--dx" in sys.argv else None
    t, diff = [], []
    with open(f"{out}/probes.csv") as f:
        for row in csv.DictReader(f):
            t.append(float(row["t"]))
            diff.append(float(row["level_left"]) - float(row["level_right"]))
    # Extremes: sign changes of the slope, keeping the largest |diff| between zero crossings.
    peaks = []
    start = 0
    for k in range(1, len(diff)):
        if (diff[k] > 0) != (diff[k - 1] > 0) or k == len(diff) - 1:
            seg = range(start, k)
            if len(seg):
                j = max(seg, key=lambda i: abs(diff[i]))
                peaks.append((t[j], diff[j]))
            start = k
    if dx:
        peaks = [(tp, d) for tp, d in peaks if abs(d) >= dx]  # swings, not surface noise
    print("t_s,level_difference_m")
    for tp, d in peaks:
        print(f"{tp:.3f},{d:+.4f}")
    amps = [abs(d) for _, d in peaks]
    if len(amps) >= 2:
        ratios = [b / a for a, b in zip(amps, amps[1:])]
        print("# amplitude ratio per half period: " + ", ".join(f"{r:.2f}" for r in ratios))
    last = diff[-1]
    print(f"# final level difference: {last:+.4f} m" + (f" = {last / dx:+.2f} dx" if dx else ""))
    if dx:
        settled = next((tt for tt, d in zip(t, diff) if all(abs(x) < dx for x in diff[t.index(tt):])), None)
        print(f"# |difference| < dx from t = {settled} s on")
    return 0


if __name__ == "__main__":
    sys.exit(main())
