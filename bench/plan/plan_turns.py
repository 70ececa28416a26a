#!/usr/bin/env python3
"""plan_turns.py PLAN.json...: how hard each robot of a plan turns, one line per plan.

For each robot: its path length, the most it turns over any 1 m of its own path (the sum
of |wrapped heading change| over the steps whose arc lies within a 1 m window) and over its
last metre, the
measure of docs/planner.md's "Centerline: grid Dijkstra vs OMPL". Turning on the spot
counts in full (it takes no arc). A measuring aid for the comparison, not a test.
"""
import json
import math
import sys

WINDOW_M = 1.0


def wrap(a):
    return math.atan2(math.sin(a), math.cos(a))


def turns(points):
    """(path length, max turn over any WINDOW_M of arc, turn over the last WINDOW_M) of
    [[t, x, y, phi], ...]."""
    steps = []  # (arc, |turn|) of each step
    for p, q in zip(points, points[1:]):
        steps.append((math.hypot(q[1] - p[1], q[2] - p[2]), abs(wrap(q[3] - p[3]))))
    best, lo, arc, turn = 0.0, 0, 0.0, 0.0
    for hi, (ds, dphi) in enumerate(steps):
        arc += ds
        turn += dphi
        while arc > WINDOW_M and lo < hi:
            arc -= steps[lo][0]
            turn -= steps[lo][1]
            lo += 1
        best = max(best, turn)
    return sum(s[0] for s in steps), best, turn


def main():
    for name in sys.argv[1:]:
        with open(name) as f:
            plan = json.load(f)
        out = [name, plan["status"]]
        for robot in ("left", "right"):
            if plan.get(robot):
                length, worst, last = turns(plan[robot])
                out.append(f"{robot} {length:.2f} m, max {worst:.2f} rad/m, last {last:.2f} rad")
        print("; ".join(out))


if __name__ == "__main__":
    main()
