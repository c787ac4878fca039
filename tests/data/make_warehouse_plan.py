#!/usr/bin/env python3
"""Writes tests/data/warehouse-10-20-10-2-1-random-1-N50.txt: a conflict-free plan for the
first 50 robots of warehouse-10-20-10-2-1-random-1.scen, in lacam3's text format.

Independent of TRACS's C++ code on purpose (the validator test compares against it). Each
robot takes a BFS shortest path that avoids every other robot's start and goal cell, so
waiting robots and parked robots are never in the way; robot i then departs at the earliest
step at which its path conflicts with none of robots 0..i-1. Costs are computed the lacam3
way: the step after which a robot never leaves its goal; makespan = number of steps - 1.
Run once: python3 make_warehouse_plan.py (stdlib only)."""
import collections, os

HERE = os.path.dirname(os.path.abspath(__file__))
N = 50

def read_map(path):
    lines = open(path).read().split("\n")
    h = int(lines[1].split()[1]); w = int(lines[2].split()[1])
    rows = lines[4:4 + h]
    return w, h, {(x, y) for y in range(h) for x in range(w) if rows[y][x] in ".GSE"}

def read_scen(path, n):
    out = []
    for line in open(path).read().split("\n")[1:]:
        f = line.split("\t")
        if len(f) == 9:
            out.append(((int(f[4]), int(f[5])), (int(f[6]), int(f[7]))))
    return out[:n]

def bfs_path(free, s, g, banned):
    prev = {s: None}
    q = collections.deque([s])
    while q:
        c = q.popleft()
        if c == g:
            break
        for d in ((1, 0), (-1, 0), (0, 1), (0, -1)):
            n = (c[0] + d[0], c[1] + d[1])
            if n in free and n not in prev and (n not in banned or n == g):
                prev[n] = c
                q.append(n)
    path = [g]
    while path[-1] != s:
        path.append(prev[path[-1]])
    return path[::-1]

def main():
    w, h, free = read_map(os.path.join(HERE, "warehouse-10-20-10-2-1.map"))
    robots = read_scen(os.path.join(HERE, "warehouse-10-20-10-2-1-random-1.scen"), N)
    special = {p for r in robots for p in r}
    timed = []  # per robot: list of cells for t = 0..arrival
    for s, g in robots:
        path = bfs_path(free, s, g, special - {s, g})
        delay = 0
        while True:
            mine = [s] * delay + path
            ok = True
            for other in timed:
                at = lambda p, t: p[min(t, len(p) - 1)]
                for t in range(max(len(mine), len(other))):
                    if at(mine, t) == at(other, t) or (
                        t > 0 and at(mine, t) == at(other, t - 1) and at(mine, t - 1) == at(other, t)):
                        ok = False
                        break
                if not ok:
                    break
            if ok:
                break
            delay += 1
        timed.append(mine)
    T = max(len(p) for p in timed)
    steps = [[p[min(t, len(p) - 1)] for p in timed] for t in range(T)]
    def cost(i):
        c = T
        while c > 0 and steps[c - 1][i] == robots[i][1]:
            c -= 1
        return c
    soc = sum(cost(i) for i in range(N))
    out = [f"agents={N}", "map_file=warehouse-10-20-10-2-1.map", "solver=make_warehouse_plan.py",
           "solved=1", f"soc={soc}", f"makespan={T - 1}", "comp_time=0", "seed=0", "",
           "starts=" + "".join(f"({x},{y})," for (x, y), _ in robots),
           "goals=" + "".join(f"({x},{y})," for _, (x, y) in robots), "solution="]
    for t, config in enumerate(steps):
        out.append(f"{t}:" + "".join(f"({x},{y})," for x, y in config))
    name = os.path.join(HERE, f"warehouse-10-20-10-2-1-random-1-N{N}.txt")
    open(name, "w").write("\n".join(out) + "\n")
    print(name, "soc", soc, "makespan", T - 1)

main()
