#!/usr/bin/env python3
"""Paired shift of J_N between two arms of a clogbox study, per sweep.

The arms of a study share seeds: run k of a sweep starts from the same fill in every arm, so the
effect of a knob is best read run by run. For each run present in both arms, I_k = 1 when the
avalanche clogged with s < N. The shift is mean(I_default - I_other) (the change of J_N), with a
95% interval from the normal approximation of the paired differences, the discordant pairs and
McNemar's exact two-sided p-value (a binomial test on the discordant pairs). With two sweeps it
also gives the difference of their shifts (independent sweeps: the variances add).

usage: scripts/paired_shift.py STUDY_DIR ARM_A ARM_B SWEEP [SWEEP...] [--N 15,50]
e.g.   scripts/paired_shift.py docs/fidelity/restitution default restitution-0 heptagon-4.5 square-4.5
"""
import argparse
import csv
import math
import sys


def clogs_below(row, n):
    return row["outcome"] == "clogged" and int(row["s"]) < n


def load(path):
    with open(path, newline="") as f:
        return {int(r["run"]): r for r in csv.DictReader(f) if r["sequence_end"] == "1"}


def mcnemar_p(b, c):
    """Exact two-sided McNemar p-value for b and c discordant pairs."""
    n = b + c
    if n == 0:
        return 1.0
    k = min(b, c)
    tail = sum(math.comb(n, i) for i in range(k + 1)) / 2 ** n
    return min(1.0, 2 * tail)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("study")
    ap.add_argument("arm_a")
    ap.add_argument("arm_b")
    ap.add_argument("sweeps", nargs="+")
    ap.add_argument("--N", default="15,50")
    o = ap.parse_args()
    ns = [int(x) for x in o.N.split(",")]
    print(f"{'sweep':<16}{'N':>4}{'pairs':>7}{'shift':>8}  {'95%':<17}{'a only':>7}{'b only':>7}{'McNemar p':>11}")
    shifts = {}
    for sw in o.sweeps:
        try:
            a = load(f"{o.study}/{o.arm_a}/{sw}/runs.csv")
            b = load(f"{o.study}/{o.arm_b}/{sw}/runs.csv")
        except OSError as e:
            sys.exit(f"paired_shift: {e}")
        runs = sorted(set(a) & set(b))
        if len(runs) < 2:
            sys.exit(f"paired_shift: {sw}: fewer than 2 runs in both arms")
        for n in ns:
            d = [int(clogs_below(a[k], n)) - int(clogs_below(b[k], n)) for k in runs]
            m = sum(d) / len(d)
            var = sum((x - m) ** 2 for x in d) / (len(d) - 1)
            se = math.sqrt(var / len(d))
            only_a, only_b = d.count(1), d.count(-1)
            shifts[(sw, n)] = (m, se)
            print(f"{sw:<16}{n:>4}{len(d):>7}{m:>8.3f}  [{m - 1.96 * se:6.3f}, {m + 1.96 * se:6.3f}]"
                  f"{only_a:>7}{only_b:>7}{mcnemar_p(only_a, only_b):>11.4f}")
    if len(o.sweeps) == 2:
        s1, s2 = o.sweeps
        for n in ns:
            (m1, e1), (m2, e2) = shifts[(s1, n)], shifts[(s2, n)]
            dm, de = m1 - m2, math.sqrt(e1 ** 2 + e2 ** 2)
            print(f"shift of {s1} minus shift of {s2}, N = {n}: {dm:.3f} [{dm - 1.96 * de:.3f}, {dm + 1.96 * de:.3f}]")


if __name__ == "__main__":
    main()
