#!/usr/bin/env python3
"""An ESTIMATE of what `--precision H` saves on a grid, from J values measured elsewhere.

Reads a summary.csv (e.g. of a fixed-size batch) and treats each point's J_N as the true J of a
point of the target study. For each point it computes the EXPECTED final size the rule of
engine/include/clogbox/precision.h gives (pilot of m runs, size from the pilot's Wilson interval,
largest over the N, clamped to [m, max-runs]) by summing over every pilot outcome, and compares
the sum with max-runs per point. Two readings of "true J":
  observed      J_N as measured;
  conservative  the end of its 95% Wilson interval nearest 1/2 (a point seen at J = 1 in 32 runs
                may well be 0.9, whose pilots more often ask for more runs).
Assumes every run is an avalanche (no unsettled runs) and, with two N, that J_small <= J_large
(a clog before N1 is a clog before N2): the pilot's counts are multinomial.

  scripts/estimate_precision_saving.py SUMMARY.csv [--precision 0.0253] [--max-runs 1500]
      [--min-runs M] [--N 15,50]
"""
import argparse
import csv
import math
import sys

Z = 1.959963984540054


def wilson(k, n):
    if n == 0:
        return 0.0, 1.0
    p = k / n
    d = 1 + Z * Z / n
    c = (p + Z * Z / (2 * n)) / d
    h = Z * math.sqrt(p * (1 - p) / n + Z * Z / (4 * n * n)) / d
    return max(0.0, c - h), min(1.0, c + h)


def halfwidth(p, n):
    return Z * math.sqrt(p * (1 - p) * n + Z * Z / 4) / (n + Z * Z)


def trials_for(p, h, cap):
    if halfwidth(p, cap) > h:
        return cap
    lo, hi = 1, cap
    while lo < hi:
        mid = (lo + hi) // 2
        if halfwidth(p, mid) <= h:
            hi = mid
        else:
            lo = mid + 1
    return lo


def planning_value(k, n):
    lo, hi = wilson(k, n)
    if lo <= 0.5 <= hi:
        return 0.5
    return hi if hi < 0.5 else lo


def default_pilot(h, max_runs):
    for m in range(1, max_runs + 1):
        if trials_for(planning_value(m, m), h, m + 1) <= m:
            return m
    return max_runs


def size_for(k, m, h, max_runs):
    """Runs the rule asks for after a pilot of m runs with k clogs (trials = runs)."""
    return min(max(trials_for(planning_value(k, m), h, max_runs + 1), m), max_runs)


def log_binom(n, k):
    return math.lgamma(n + 1) - math.lgamma(k + 1) - math.lgamma(n - k + 1)


def expected_size(js, m, h, max_runs):
    """E[final size] for true J_N values js (ascending N), pilot m."""
    sizes = [size_for(k, m, h, max_runs) for k in range(m + 1)]
    if len(js) == 1:
        j = js[0]
        return sum(math.exp(log_binom(m, k) + (k * math.log(j) if k else 0) +
                            ((m - k) * math.log(1 - j) if m - k else 0)) * sizes[k]
                   for k in range(m + 1) if not (j == 0 and k) and not (j == 1 and k < m))
    # Two N: a run clogs before N1 (a), between N1 and N2 (b), or not before N2 (c).
    a, b = js[0], max(js[1] - js[0], 0.0)
    c = max(1 - a - b, 0.0)
    total = 0.0
    for k1 in range(m + 1):
        if a == 0 and k1:
            continue
        for k2 in range(k1, m + 1):
            nb, nc = k2 - k1, m - k2
            if (b == 0 and nb) or (c == 0 and nc):
                continue
            lp = math.lgamma(m + 1) - math.lgamma(k1 + 1) - math.lgamma(nb + 1) - math.lgamma(nc + 1)
            lp += (k1 * math.log(a) if k1 else 0) + (nb * math.log(b) if nb else 0) + \
                (nc * math.log(c) if nc else 0)
            total += math.exp(lp) * max(sizes[k1], sizes[k2])
    return total


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("summary")
    ap.add_argument("--precision", type=float, default=0.0253)
    ap.add_argument("--max-runs", type=int, default=1500)
    ap.add_argument("--min-runs", type=int, default=0, help="the pilot [default: clogbox's]")
    ap.add_argument("--N", default="15,50")
    a = ap.parse_args()
    ns = [int(x) for x in a.N.split(",")]
    m = a.min_runs or default_pilot(a.precision, a.max_runs)
    rows = list(csv.DictReader(open(a.summary)))
    print(f"ESTIMATE: --precision {a.precision} --max-runs {a.max_runs}, pilot {m}; "
          f"true J taken from {a.summary} ({len(rows)} points)")
    print(f"{'shape':9} {'D':>4} {'runs':>5} " +
          " ".join(f"{'J_' + str(n):>6}" for n in ns) + f" {'E[n] obs':>9} {'E[n] cons':>9}")
    sums = {"observed": 0.0, "conservative": 0.0}
    for r in rows:
        runs = int(r["runs"])
        observed = [float(r[f"J_{n}"]) for n in ns]
        conservative = []
        for n in ns:
            k = round(float(r[f"J_{n}"]) * runs)
            conservative.append(planning_value(k, runs))
        # J_N grows with N: keep the conservative values ordered too.
        for i in range(1, len(conservative)):
            conservative[i] = max(conservative[i], conservative[i - 1])
        e_obs = expected_size(observed, m, a.precision, a.max_runs)
        e_cons = expected_size(conservative, m, a.precision, a.max_runs)
        sums["observed"] += e_obs
        sums["conservative"] += e_cons
        print(f"{r['shape']:9} {r['aperture']:>4} {runs:5d} " +
              " ".join(f"{j:6.3f}" for j in observed) + f" {e_obs:9.0f} {e_cons:9.0f}")
    fixed = a.max_runs * len(rows)
    for name, total in sums.items():
        print(f"{name:12}: {total:9.0f} avalanches expected instead of {fixed} "
              f"({fixed / total:.2f}x fewer)")


if __name__ == "__main__":
    sys.exit(main())
