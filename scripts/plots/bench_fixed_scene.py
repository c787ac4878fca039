"""Fixed-scene figure (paper Figs. 3 and 8): success rate, planning time, makespan and
flowtime against N, one line per planner (and variant).

usage: bench_fixed_scene.py RUNS_CSV OUT_PNG
"""
import sys

from bench_common import group, mean, median, num, plt, read_runs, save, series_key, style


def main(runs_csv, out_png):
    rows = read_runs(runs_csv)
    with_variant = len({r["variant"] for r in rows}) > 1
    series = group(rows, lambda r: series_key(r, with_variant))
    fig, axes = plt.subplots(2, 2, figsize=(10, 7))
    panels = [
        ("success_rate", "Success rate (%)", False, lambda rs: 100 * mean(num(r, "success_rate") for r in rs)),
        ("planning_ms", "Planning time (s, median)", True, lambda rs: median(num(r, "planning_ms") / 1000 for r in rs)),
        ("makespan", "Makespan (steps, valid runs)", False, lambda rs: mean(num(r, "makespan") for r in rs if r["valid"] == "true")),
        ("flowtime", "Flowtime (steps, valid runs)", False, lambda rs: mean(num(r, "flowtime") for r in rs if r["valid"] == "true")),
    ]
    for ax, (_, label, logy, stat) in zip(axes.flat, panels):
        for i, (name, rs) in enumerate(sorted(series.items())):
            by_n = group(rs, lambda r: int(r["n"]))
            xs, ys = [], []
            for n in sorted(by_n):
                y = stat(by_n[n])
                if y is not None:
                    xs.append(n)
                    ys.append(y)
            if xs:
                ax.plot(xs, ys, label=name, **style(i))
        ax.set_xlabel("Number of robots N")
        ax.set_ylabel(label)
        if logy:
            ax.set_yscale("log")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    maps = sorted({r["map"] for r in rows})
    fig.suptitle(f"Fixed scene: {', '.join(maps)}")
    save(fig, out_png)


if __name__ == "__main__":
    main(*sys.argv[1:3])
