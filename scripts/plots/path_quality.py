#!/usr/bin/python3
"""Path-quality figure (paper sec. III, "Path Quality"): (a) mean path length per distance
bucket, shortest grid path beside the TRACS route; (b) distribution of the route / shortest
ratio per bucket (box: interquartile range, whiskers: 5th-95th percentile).

Usage: path_quality.py PAIRS_CSV OUT_PNG [TITLE]
PAIRS_CSV has columns start_x,start_y,goal_x,goal_y,bfs_distance,route_length,ratio,bucket;
rows with route_length < 0 (not routed) are left out.
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

BUCKETS = ["0-20", "20-50", "50-100", "100+"]


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    pairs_csv, out_png = sys.argv[1], sys.argv[2]
    title = sys.argv[3] if len(sys.argv) > 3 else "Path quality"
    shortest = {b: [] for b in BUCKETS}
    routed = {b: [] for b in BUCKETS}
    ratio = {b: [] for b in BUCKETS}
    with open(pairs_csv, newline="") as f:
        for row in csv.DictReader(f):
            b = row["bucket"]
            if b not in ratio or int(row["route_length"]) < 0:
                continue
            shortest[b].append(int(row["bfs_distance"]))
            routed[b].append(int(row["route_length"]))
            ratio[b].append(float(row["ratio"]))
    present = [b for b in BUCKETS if ratio[b]]
    if not present:
        sys.exit("path_quality.py: no routed pairs in " + pairs_csv)

    def mean(v):
        return sum(v) / len(v)

    fig, (ax_a, ax_b) = plt.subplots(1, 2, figsize=(10, 4))
    xs = range(len(present))
    width = 0.38
    ax_a.bar([x - width / 2 for x in xs], [mean(shortest[b]) for b in present], width,
             label="shortest grid path (BFS)", color="#9e9e9e")
    bars = ax_a.bar([x + width / 2 for x in xs], [mean(routed[b]) for b in present], width,
                    label="TRACS route", color="#1f77b4")
    for bar, b in zip(bars, present):
        ax_a.annotate(f"x{mean(ratio[b]):.3f}", (bar.get_x() + bar.get_width() / 2,
                                                 bar.get_height()),
                      ha="center", va="bottom", fontsize=8)
    ax_a.set_xticks(list(xs), present)
    ax_a.set_xlabel("shortest-path distance bucket (cells)")
    ax_a.set_ylabel("mean path length (moves)")
    ax_a.set_title("(a) mean path length")
    ax_a.legend(fontsize=8, loc="upper left")

    ax_b.boxplot([ratio[b] for b in present], whis=(5, 95), showfliers=False, showmeans=True,
                 meanprops={"marker": "^", "markerfacecolor": "white",
                            "markeredgecolor": "black", "markersize": 5})
    ax_b.set_xticks([i + 1 for i in xs], [f"{b}\n(n={len(ratio[b])})" for b in present])
    ax_b.axhline(1.0, color="#555555", linewidth=0.8, linestyle="--")
    ax_b.set_xlabel("shortest-path distance bucket (cells)")
    ax_b.set_ylabel("route length / shortest length")
    ax_b.set_title("(b) ratio (box: IQR, whiskers: p5-p95, ^: mean)")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(out_png, dpi=130)


if __name__ == "__main__":
    main()
