"""MovingAI figure: per planner, solved scens (%) and median planning time against N.

usage: bench_movingai.py RUNS_CSV OUT_PNG
"""
import sys

from bench_common import group, median, num, plt, read_runs, save, style


def main(runs_csv, out_png):
    rows = read_runs(runs_csv)
    series = group(rows, lambda r: r["planner"])
    fig, (ax_ok, ax_t) = plt.subplots(1, 2, figsize=(10, 4))
    for i, (p, rs) in enumerate(series.items()):
        by_n = group(rs, lambda r: int(r["n"]))
        ns = sorted(by_n)
        solved = [100 * sum(r["solved"] == "true" for r in by_n[n]) / len(by_n[n]) for n in ns]
        times = [median(num(r, "planning_ms") / 1000 for r in by_n[n]) for n in ns]
        ax_ok.plot(ns, solved, label=p, **style(i))
        ax_t.plot(ns, times, label=p, **style(i))
    ax_ok.set_xlabel("Number of robots N")
    ax_ok.set_ylabel("Scens solved (%)")
    ax_ok.set_ylim(-5, 105)
    ax_t.set_xlabel("Number of robots N")
    ax_t.set_ylabel("Planning time (s, median, log)")
    ax_t.set_yscale("log")
    for ax in (ax_ok, ax_t):
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(f"MovingAI: {', '.join(sorted({r['map'] for r in rows}))} (stay)")
    save(fig, out_png)


if __name__ == "__main__":
    main(*sys.argv[1:3])
