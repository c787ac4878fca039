"""Planning-budget figure (paper Fig. 4): largest N solved within the budget per planner,
planning time against N (log-log) with the budget line, success rate against N (bubble size
proportional to success rate).

usage: bench_budget.py RUNS_CSV OUT_PNG BUDGET_S
"""
import sys

from bench_common import group, num, plt, read_runs, save, style


def main(runs_csv, out_png, budget_s):
    budget_s = float(budget_s)
    rows = read_runs(runs_csv)
    planners = list(dict.fromkeys(r["planner"] for r in rows))
    by_planner = group(rows, lambda r: r["planner"])
    fig, (ax_bar, ax_time, ax_sr) = plt.subplots(1, 3, figsize=(14, 4.2))
    largest = []
    for p in planners:
        ok = [int(r["n"]) for r in by_planner[p] if r.get("within_budget") == "true"]
        largest.append(max(ok) if ok else 0)
    bars = ax_bar.bar(planners, largest, color=[f"C{i}" for i in range(len(planners))])
    for b, v in zip(bars, largest):
        ax_bar.annotate(str(v), (b.get_x() + b.get_width() / 2, v), ha="center", va="bottom")
    ax_bar.set_ylabel("Largest N solved within budget")
    ax_bar.set_xlabel("Planner")
    if any(largest):
        ax_bar.set_yscale("log")
    for i, p in enumerate(planners):
        rs = sorted(by_planner[p], key=lambda r: int(r["n"]))
        xs = [int(r["n"]) for r in rs]
        ts = [max(num(r, "planning_ms") / 1000, 1e-3) for r in rs]
        ax_time.plot(xs, ts, label=p, color=f"C{i}", **style(i))
        failed = [(x, t) for x, t, r in zip(xs, ts, rs) if r.get("within_budget") != "true"]
        if failed:
            ax_time.scatter(*zip(*failed), marker="x", s=80, color=f"C{i}", zorder=5)
        srs = [100 * num(r, "success_rate") for r in rs]
        ax_sr.scatter(xs, srs, s=[8 + 2 * s for s in srs], alpha=0.6, label=p, color=f"C{i}")
    ax_time.axhline(budget_s, color="red", linestyle="--", label=f"budget {budget_s:g} s")
    ax_time.set_xscale("log", base=2)
    ax_time.set_yscale("log")
    ax_time.set_xlabel("Number of robots N (log)")
    ax_time.set_ylabel("Planning time (s, log)")
    ax_time.legend(fontsize=8)
    ax_time.grid(True, which="both", alpha=0.3)
    ax_sr.set_xscale("log", base=2)
    ax_sr.set_xlabel("Number of robots N (log)")
    ax_sr.set_ylabel("Success rate (%)")
    ax_sr.set_ylim(-5, 110)
    ax_sr.legend(fontsize=8)
    ax_sr.grid(True, alpha=0.3)
    maps = sorted({r["map"] for r in rows})
    fig.suptitle(f"Planning budget {budget_s:g} s: {', '.join(maps)} (x: failed or over budget)")
    save(fig, out_png)


if __name__ == "__main__":
    main(*sys.argv[1:4])
