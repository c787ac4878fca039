"""Traffic heatmaps (paper Fig. 5): per planner, cell visits per cell (occupancy, top row)
and contention events per cell (bottom row), obstacles in grey.

usage: bench_traffic.py MAP_FILE CELLS_CSV RUNS_CSV OUT_PNG
"""
import sys

import numpy as np
from matplotlib.colors import LogNorm

from bench_common import group, plt, read_runs, save


def read_map(path):
    with open(path) as f:
        lines = [l.rstrip("\r\n") for l in f]
    h = int(lines[1].split()[1])
    w = int(lines[2].split()[1])
    rows = lines[4:4 + h]
    blocked = np.array([[c not in ".GSE" for c in row[:w]] for row in rows])
    return w, h, blocked


def main(map_file, cells_csv, runs_csv, out_png):
    w, h, blocked = read_map(map_file)
    cells = group(read_runs(cells_csv), lambda r: r["planner"])
    totals = {r["planner"]: r for r in read_runs(runs_csv)}
    planners = list(cells) or ["(no valid plan)"]
    aspect = w / h
    fig, axes = plt.subplots(2, len(planners), squeeze=False,
                             figsize=(min(4.2 * len(planners), 16) * max(aspect, 0.5), 7))
    for col, p in enumerate(planners):
        for row, (key, title, cmap) in enumerate([("visits", "occupancy (cell visits)", "viridis"),
                                                  ("held", "contention events", "magma")]):
            grid = np.zeros((h, w))
            for r in cells.get(p, []):
                grid[int(r["y"]), int(r["x"])] = float(r[key])
            masked = np.ma.masked_where(blocked | (grid == 0), grid)
            ax = axes[row][col]
            ax.imshow(blocked, cmap="Greys", vmin=0, vmax=2.5, interpolation="nearest")
            vmax = grid.max()
            im = ax.imshow(masked, cmap=cmap, interpolation="nearest",
                           norm=LogNorm(vmin=1, vmax=vmax) if vmax > 1 else None)
            t = totals.get(p.split(" (")[0], {})
            total = t.get("cell_visits" if key == "visits" else "contention_events", "")
            ax.set_title(f"{p}: {title}\ntotal {total}", fontsize=9)
            ax.set_xlabel("x (column)")
            ax.set_ylabel("y (row)")
            fig.colorbar(im, ax=ax, fraction=0.046, pad=0.04, label="count per cell (log)")
    save(fig, out_png)


if __name__ == "__main__":
    main(*sys.argv[1:5])
