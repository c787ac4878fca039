"""Shared helpers of the `tracs bench` figure scripts: read runs.csv, group, style."""
import csv
import statistics

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

MARKERS = "osD^v<>p*h"


def read_runs(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def num(row, key):
    v = row.get(key, "")
    return float(v) if v not in ("", None) else None


def series_key(row, with_variant):
    return f"{row['planner']} ({row['variant']})" if with_variant else row["planner"]


def group(rows, key_fn):
    out = {}
    for r in rows:
        out.setdefault(key_fn(r), []).append(r)
    return out


def mean(values):
    values = [v for v in values if v is not None]
    return statistics.fmean(values) if values else None


def median(values):
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


def style(i):
    return dict(marker=MARKERS[i % len(MARKERS)], linewidth=1.5, markersize=5)


def save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)
