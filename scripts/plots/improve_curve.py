"""The improvement phase's anytime profile: flowtime / lower bound against planning time, read
from `tracs plan --improve SEC --json` files (metrics.improve.trace). Writes a PNG and a CSV.

usage: improve_curve.py OUT.png OUT.csv PLAN.json [PLAN.json ...]
"""
import csv
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def profile(path):
    with open(path) as f:
        m = json.load(f)["metrics"]
    im = m["improve"]
    start_s = (m["planning_ms"] - im["ms"]) / 1000.0  # the plan before the phase
    lb = m["lower_bound"]
    with open(path) as f:
        threads = json.load(f)["params"].get("improve_threads", 1)
    return [(start_s + ms / 1000.0, flow / lb, flow) for ms, flow in im["trace"]], threads


def main(out_png, out_csv, plans):
    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    with open(out_csv, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["run", "threads", "seconds", "flowtime", "flowtime_over_lb"])
        for i, path in enumerate(plans, 1):
            points, threads = profile(path)
            for s, ratio, flow in points:
                w.writerow([i, threads, f"{s:.3f}", flow, f"{ratio:.4f}"])
            label = f"TRACS --improve, {threads} searcher{'s' if threads > 1 else ''}, run {i}"
            ax.step([p[0] for p in points], [p[1] for p in points], where="post", label=label,
                    linestyle="-" if threads == 1 else "--")
    ax.axhline(1.5, color="grey", linestyle="--", linewidth=1, label="issue 4 target (1.5x)")
    ax.plot([3.5], [1.67], "kx", label="lacam3 first solution (issue 4)")
    ax.set_xscale("log")
    ax.set_xlabel("planning time (s)")
    ax.set_ylabel("flowtime / lower bound")
    ax.set_title("warehouse-10-20-10-2-1, random-1, N = 1000, stay")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out_png, dpi=120)


if __name__ == "__main__":
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2], sys.argv[3:])
