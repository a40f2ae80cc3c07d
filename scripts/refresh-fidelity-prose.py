#!/usr/bin/python3
"""Rewrites the numbers of docs/fidelity.md's and the README's sentences on the confirmation's
restitution arm from its committed tables.

  scripts/refresh-fidelity-prose.py           rewrite the passages in place
  scripts/refresh-fidelity-prose.py --check   exit 1, naming each passage, if one is out of date
  ... --tables DIR                            read the tables from DIR (a test's altered copy)

The confirmation (docs/fidelity/confirm/) grows round by round. After its journals are copied back
and `scripts/refresh-doc-blocks.py` has re-run the report blocks (which also rewrites the CSVs
this script reads: study.csv, study_paired.csv, study_shapes.csv, study_differences.csv), the
prose that reads those tables (how many runs so far, the J_N, the paired shifts, what is
resolved) is rewritten here, so that no sentence quotes a number the tables no longer give. The
test FidelityProse runs `--check`.

The words of a passage say what its numbers show ("stay below", "is not resolved"). Where the
numbers stop saying it (an interval that now includes 0, a shift that changed sign), the script
stops with a message naming the claim: that sentence is for a person to rewrite, not for a
template. Nothing is written unless every passage could be made.
"""
import csv
import functools
import json
import os
import re
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
TABLES = os.path.join(ROOT, "docs/fidelity/confirm")
ARM = "restitution-0"
STUDY = os.path.join(ROOT, "assets/studies/fidelity-confirm.json")
OTHER_POINTS = [("hexagon", "6"), ("heptagon", "6"), ("triangle", "5.5"), ("square", "5.5")]
PLURAL = {"hexagon": "hexagons'", "heptagon": "heptagons'", "triangle": "triangles'",
          "square": "squares'", "disk": "disks'"}


class NeedsAPerson(Exception):
    pass


def claim(ok, what):
    if not ok:
        raise NeedsAPerson(what)


def read(name):
    with open(os.path.join(TABLES, name), encoding="utf-8") as f:
        return list(csv.DictReader(f))


class Tables:
    def __init__(self):
        self.study = {(r["arm"], r["shape"], r["aperture"]): r for r in read("study.csv")}
        self.paired = {(r["shape"], r["aperture"], r["N"]): r
                       for r in read("study_paired.csv") if r["arm"] == ARM}
        self.shapes = {(r["arm"], r["sweep"], r["aperture"], r["N"]): r
                       for r in read("study_shapes.csv")}
        self.differences = {(r["first_shape"], r["first_aperture"], r["second_shape"],
                             r["second_aperture"], r["N"]): r
                            for r in read("study_differences.csv") if r["arm"] == ARM}

    def runs(self, points):
        found = {int(self.study[(ARM, s, a)]["runs"]) for s, a in points}
        claim(len(found) == 1, f"the points {points} have run different numbers of runs: {found}")
        return found.pop()

    def j(self, shape, aperture, n, arm=ARM):
        r = self.study[(arm, shape, aperture)]
        return float(r["J_" + n]), float(r["J_" + n + "_low"]), float(r["J_" + n + "_high"])

    def shift(self, shape, aperture, n):
        r = self.paired[(shape, aperture, n)]
        return float(r["shift"]), float(r["shift_low"]), float(r["shift_high"])

    def difference(self, sweep, aperture, n, arm=ARM):
        """J_N(first) - J_N(second) of the sweep's two shapes, as study_shapes.csv lists them."""
        r = self.shapes[(arm, sweep, aperture, n)]
        return float(r["difference"]), float(r["low"]), float(r["high"])


@functools.lru_cache(maxsize=None)
def target_runs():
    """The runs a point the confirmation is planned for: its prose says "so far" until then."""
    with open(STUDY, encoding="utf-8") as f:
        return int(json.load(f)["runs"])


def so_far(k):
    claim(k <= target_runs(), f"{k} runs a point, more than the study's {target_runs()}")
    return " so far" if k < target_runs() else ""


def f2(x):
    # Rounded to 9 places first: a difference of two shares stored as -0.2549999999999999 is
    # -0.255, which the tables print as -0.255 and the prose as -0.26.
    s = f"{round(x, 9):.2f}"
    return "0.00" if s == "-0.00" else s


def interval(value):
    v, lo, hi = value
    # A bound that is not 0 but rounds to it gets a third digit: [0.00, 0.15] would read as an
    # interval that reaches 0, which one that excludes it by 0.002 does not.
    def bound(x):
        return f"{round(x, 9):.3f}" if f2(x) == "0.00" and x != 0 else f2(x)
    return f"{f2(v)} [{bound(lo)}, {bound(hi)}]"


def negated(value):
    v, lo, hi = value
    return (-v, -hi, -lo)


def resolved(value):
    return value[1] > 0 or value[2] < 0


def p_value(p):
    return f"{p:.0e}" if p < 1e-3 else f"{p:.2g}"


def wrap(text, indent="", width=100):
    """Greedy filling to `width` columns, later lines indented (a list item's two spaces)."""
    lines, line = [], None
    for word in text.split(" "):
        if line is None:
            line = word
        elif len(line) + 1 + len(word) > width:
            lines.append(line)
            line = indent + word
        else:
            line += " " + word
    lines.append(line)
    return "\n".join(lines)


def other_points_bullet(t):
    k = t.runs(OTHER_POINTS)
    hex50, hept50 = t.shift("hexagon", "6", "50"), t.shift("heptagon", "6", "50")
    text = " ".join([
        f"**The threshold at 0 at the other four points: {k} runs each{so_far(k)}.**",
        f"At D = 6 hexagons' `J_50` is {interval(t.j('hexagon', '6', '50'))}",
        f"and heptagons' {interval(t.j('heptagon', '6', '50'))}",
        "(with the default, 200 runs each, 0.60 and 0.485):",
        f"difference {interval(t.difference('hexagon-heptagon-6', '6', '50'))};",
        f"over the {k} pairs the knob shifts hexagons' `J_50` by {interval(hex50)}",
        f"and heptagons' by {interval(hept50)}.",
        f"At D = 5.5 triangles' `J_15` is {interval(t.j('triangle', '5.5', '15'))}",
        f"against squares' {interval(t.j('square', '5.5', '15'))}:",
        f"difference {interval(t.difference('triangle-square-5.5', '5.5', '15'))},",
        "where with the default it is",
        f"{interval(t.difference('triangle-square-5.5', '5.5', '15', 'default'))};",
        f"the knob shifts squares' `J_15` by {interval(t.shift('square', '5.5', '15'))}",
        f"and triangles' by {interval(t.shift('triangle', '5.5', '15'))}."])
    found = []
    for sweep, aperture, first, second in [("triangle-square-5.5", "5.5", "triangles", "squares"),
                                           ("hexagon-heptagon-6", "6", "hexagons", "heptagons")]:
        apart = [(n, t.difference(sweep, aperture, n)) for n in ("15", "50")
                 if resolved(t.difference(sweep, aperture, n))]
        if not apart:
            continue
        signs = {d[0] < 0 for _, d in apart}
        claim(len(signs) == 1, f"{first} against {second}: resolved in both directions")
        side = "below" if signs.pop() else "above"
        same = all((t.difference(sweep, aperture, n, "default")[0] < 0) == (d[0] < 0)
                   for n, d in apart)
        where = " and ".join(f"`J_{n}` ({interval(d)})" for n, d in apart)
        found.append(f"with the threshold at 0 {first} {'stay' if same else 'are'} {side} {second}"
                     f" at {where}" + (", as with the default" if same else ""))
    for word, sign in (("lowers", -1), ("raises", 1)):
        moved = []
        for shape, aperture in sorted(OTHER_POINTS):
            for n in ("15", "50"):
                s = t.shift(shape, aperture, n)
                if resolved(s) and (s[0] > 0) == (sign > 0):
                    # The interval and McNemar's exact test can disagree at the edge: say so.
                    p = float(t.paired[(shape, aperture, n)]["mcnemar_p"])
                    edge = f" (McNemar's exact p = {p_value(p)}: at the edge)" if p > 0.05 else ""
                    moved.append(f"{PLURAL[shape]} `J_{n}` by "
                                 f"{interval(negated(s) if sign < 0 else s)}{edge}")
        if moved:
            found.append(f"the knob {word} " + (", ".join(moved[:-1]) + " and " + moved[-1]
                                                  if len(moved) > 1 else moved[0]))
    if found:
        widths = [t.shift(s, a, n)[2] - t.shift(s, a, n)[1] for s, a in OTHER_POINTS
                  for n in ("15", "50")]
        text += (" Resolved at this sample size: " + "; ".join(found) + f" (an interval of a "
                 f"shift at {k} pairs spans about {sum(widths) / len(widths):.2f}).")
    return wrap("- " + text, "  ")


def heptagon_disk_bullet(t):
    k = t.runs([("heptagon", "3.5"), ("disk", "3.5"), ("heptagon", "4.5"), ("disk", "4.5")])
    hept15, disk15 = t.shift("heptagon", "3.5", "15"), t.shift("disk", "3.5", "15")
    hept50, disk50 = t.shift("heptagon", "3.5", "50"), t.shift("disk", "3.5", "50")
    for name, s in [("heptagons' J_15", hept15), ("disks' J_15", disk15),
                    ("heptagons' J_50", hept50), ("disks' J_50", disk50)]:
        claim(resolved(s) and s[0] < 0, f"the knob lowers {name} at D = 3.5 (resolved)")
    of_shifts = t.differences[("disk", "3.5", "heptagon", "3.5", "15")]
    of_shifts = (float(of_shifts["difference"]), float(of_shifts["low"]),
                 float(of_shifts["high"]))
    # disk's shift - heptagon's: negative where the knob lowers disks' J_15 more. The other way
    # (heptagons moving towards the paper's "below disks") is for a person to write up.
    claim(not resolved(of_shifts) or of_shifts[0] < 0,
          "the knob does not lower heptagons' J_15 at D = 3.5 more than disks' (resolved)")
    shifts_differ = resolved(of_shifts)
    # study_shapes.csv lists disks first: disk - heptagon, negative where heptagons clog more.
    def diff(aperture, n, arm=ARM):
        return t.difference("heptagon-disk-small", aperture, n, arm)

    d15, d50, d50_45 = diff("3.5", "15"), diff("3.5", "50"), diff("4.5", "50")
    claim(resolved(d15) and d15[0] < 0, "heptagons clog more than disks at D = 3.5 (J_15)")
    claim(resolved(d50) and d50[0] < 0, "heptagons clog more than disks at D = 3.5 (J_50)")
    claim(resolved(d50_45) and d50_45[0] < -0.3, "the gap at D = 4.5 stays wide (J_50)")
    # The paired counts: only_reference clogged before N with the default only, only_arm with
    # the threshold at 0 only.
    h15, k15 = t.paired[("heptagon", "3.5", "15")], t.paired[("disk", "3.5", "15")]
    h50, k50 = t.paired[("heptagon", "3.5", "50")], t.paired[("disk", "3.5", "50")]
    disk45 = t.study[(ARM, "disk", "4.5")]
    hept45 = t.study[(ARM, "heptagon", "4.5")]
    emptied = int(disk45["avalanches"]) - int(disk45["clogs"])  # silos that emptied: censored
    text = (
        f"**Heptagons against disks with the restitution threshold at 0: {k} runs each{so_far(k)}.** "
        f"At D = 3.5 the knob lowers both heptagons' and disks' `J_15`: over the {k} pairs, "
        f"{h15['only_reference']} heptagon runs that clogged before 15 grains with the default "
        f"pass 15 or more at threshold 0, and {h15['only_arm']} go the other way (shift of `J_15` "
        f"{interval(hept15)}, McNemar p = {p_value(float(h15['mcnemar_p']))}), where disks move "
        f"{k15['only_reference']} against {k15['only_arm']} ({interval(disk15)}, p = "
        f"{p_value(float(k15['mcnemar_p']))}); the difference of the two shifts, "
        f"{interval(of_shifts)}, " + ("is resolved: the knob lowers disks' `J_15` more than "
        "heptagons'." if shifts_differ else "is not resolved.") + " Before 50 grains the knob "
        f"moves disks as well: "
        f"{h50['only_reference']} heptagon and {k50['only_reference']} disk runs pass 50 grains "
        f"that did not with the default, and {h50['only_arm']} and {k50['only_arm']} the other "
        f"way (shifts of `J_50` {interval(hept50)} and {interval(disk50)}). Heptagons' `J_15` is "
        f"then {interval(t.j('heptagon', '3.5', '15'))} against disks' "
        f"{interval(t.j('disk', '3.5', '15'))}: the difference, {interval(d15)}, is resolved, "
        f"where with the default it is {interval(diff('3.5', '15', 'default'))}. Before 50 grains "
        f"they still differ ({f2(t.j('heptagon', '3.5', '50')[0])} against "
        f"{f2(t.j('disk', '3.5', '50')[0])}, {interval(d50)}). At D = 4.5 the gap stays wide "
        f"(`J_50` {interval(t.j('heptagon', '4.5', '50'))} against "
        f"{interval(t.j('disk', '4.5', '50'))}, difference {interval(d50_45)}; mean avalanche "
        f"{float(hept45['mean_s']):.0f} against {float(disk45['mean_s']):.0f} grains, a lower "
        f"bound for disks, whose silo emptied without a clog in {emptied} of the {k} runs). So at "
        f"{k} runs the threshold at 0 lowers " + ("disks' `J_15` at the paper's small aperture "
        "more than heptagons'" if shifts_differ else "both shapes' `J_15` at the paper's small "
        "aperture by about as much") + ", and heptagons stay above disks, where the paper has "
        "them below. From 38 "
        f"to 62 runs the difference was not resolved (at 38: -0.08 [-0.28, 0.14]) while disks' "
        f"shift grew from -0.03 to -0.19 and heptagons' stayed between -0.24 and -0.29; "
        + (f"the arm's {target_runs()} runs will say how far apart they stay (the interval at {k} "
           f"runs spans {d15[2] - d15[1]:.2f})." if so_far(k) else
           f"at the arm's full {k} runs disks' shift is {f2(disk15[0])} and heptagons' "
           f"{f2(hept15[0])}, a difference of {interval(of_shifts)}."))
    return wrap("- " + text, "  ")


def top_sentences(t):
    k = t.runs(OTHER_POINTS)
    h = t.runs([("heptagon", "3.5"), ("disk", "3.5")])
    tri, sq = t.j("triangle", "5.5", "50"), t.j("square", "5.5", "50")
    claim(resolved(t.difference("triangle-square-5.5", "5.5", "50")) and tri[0] < sq[0],
          "triangles stay below squares at J_50 with the threshold at 0")
    claim(resolved(t.shift("hexagon", "6", "50")), "the knob lowers hexagons' J_50 (resolved)")
    hex50, hept50 = t.j("hexagon", "6", "50"), t.j("heptagon", "6", "50")
    d15 = t.difference("heptagon-disk-small", "3.5", "15")
    over = (f"over the first {h} of the confirmation's runs" if so_far(h) else
            f"over the confirmation's full {h} runs")
    hd = (f"With the restitution threshold at 0, {over}, "
          f"heptagons' `J_15` at D = 3.5 falls to {f2(t.j('heptagon', '3.5', '15')[0])}, but "
          f"disks' falls as well, to {f2(t.j('disk', '3.5', '15')[0])}: heptagons still clog more")
    fidelity = wrap(" ".join([
        f"but nowhere near disks. {hd} (difference {interval(d15)}),",
        "and at D = 4.5 they stay far apart.",
        f"At the arm's other four points ({k} runs each{so_far(k)}) the threshold at 0 keeps",
        f"triangles below squares (`J_50` {interval(tri)} against {interval(sq)})",
        f"and lowers hexagons' `J_50` at D = 6 from the default's 0.60 to {interval(hex50)}",
        f"(heptagons' {f2(hept50[0])}, with the default 0.485).",
        "That arm goes on (below)." if so_far(min(h, k)) else "Both arms are complete (below)."]))
    readme = wrap(" ".join([
        f"from disks. {hd} ({interval(d15)}); at D = 4.5 they stay far apart" +
        (f"; that arm's {target_runs()} runs are not done yet." if so_far(h) else "."),
        f"At its other points ({k} runs each{so_far(k)}) triangles stay below squares",
        f"(`J_50` {f2(tri[0])} against {f2(sq[0])}) and hexagons' `J_50` at D = 6 falls",
        f"from 0.60 to {f2(hex50[0])} (heptagons' {f2(hept50[0])})."]))
    return fidelity, readme


def passages(t):
    """(file, pattern of the passage as it stands, the passage as the tables give it)."""
    fidelity_top, readme_top = top_sentences(t)
    k = t.runs(OTHER_POINTS)
    h = t.runs([("heptagon", "3.5"), ("disk", "3.5")])
    asleep = [r for (arm, _, _), r in t.study.items() if arm == ARM]
    claim(all(float(r["windows_asleep"]) == 0 for r in asleep),
          "with the threshold at 0 no clog window of any shape ends asleep")
    clogs = {s: int(t.study[(ARM, s, "3.5")]["clogs"]) for s in ("heptagon", "disk")}
    fid = "docs/fidelity.md"
    return [
        (fid, r"- \*\*The threshold at 0 at the other four points:.*?(?=\n\n)",
         other_points_bullet(t)),
        (fid, r"- \*\*Heptagons against disks with the restitution threshold at 0:.*?(?=\n- \*\*)",
         heptagon_disk_bullet(t)),
        (fid, r"but nowhere near disks\. With the restitution threshold at 0, over the"
              r"\s+(?:first|confirmation's)\s.*?(?:That arm goes\s+on|Both arms are\s+complete)"
              r"\s+\(below\)\.", fidelity_top),
        ("README.md", r"from disks\. With the restitution threshold at 0, over the\s+(?:first|"
                      r"confirmation's)\s.*?\(heptagons'\s+[0-9.]+\)\.", readme_top),
        # Three counts of runs: one number where every point of the arm has the same, two
        # (heptagons and disks, the other four) while the sweeps are at different rounds.
        (fid, r"the restitution arm has run (?:\d+ runs at each point\nof heptagons and disks "
              r"\(D = 3.5 and 4.5\) and \d+ runs at each of the other four|\d+ runs at every "
              r"point\nof its three sweeps)",
         f"the restitution arm has run {h} runs at every point\nof its three sweeps" if h == k else
         f"the restitution arm has run {h} runs at each point\nof heptagons and disks (D = 3.5 "
         f"and 4.5) and {k} runs at each of the other four"),
        (fid, r"(?:\d+ pairs a point for heptagons and disks, read\nbelow; \d+ pairs at each of "
              r"the other four points, read below too\.|\d+ pairs at every point, read\nbelow\.)",
         f"{h} pairs at every point, read\nbelow." if h == k else
         f"{h} pairs a point for heptagons and disks, read\nbelow; {k} pairs at each of the other "
         f"four points, read below too."),
        (fid, r"the restitution arm has (?:\d+ of 200 at\nheptagons and disks and \d+ of 200 "
              r"elsewhere|\d+ of 200 at\nevery point)",
         f"the restitution arm has {h} of 200 at\nevery point" if h == k else
         f"the restitution arm has {h} of 200 at\nheptagons and disks and {k} of 200 elsewhere"),
        (fid, r"\(none of the \d+ heptagon and \d+ disk clog windows at D = 3.5\)",
         f"(none of the {clogs['heptagon']} heptagon and {clogs['disk']} disk clog windows at "
         f"D = 3.5)"),
    ]


def main():
    global TABLES
    args = sys.argv[1:]
    if len(args) >= 2 and args[-2] == "--tables":
        TABLES, args = args[-1], args[:-2]
    check = args == ["--check"]
    if args not in ([], ["--check"]):
        print(f"refresh-fidelity-prose: unknown arguments {' '.join(args)!r}; it takes:\n" +
              __doc__.split("\n\n")[1], file=sys.stderr)
        sys.exit(2)
    try:
        wanted = passages(Tables())
    except NeedsAPerson as e:
        sys.exit(f"the tables no longer say what a sentence claims: {e}. Rewrite it by hand "
                 f"(and this script's template).")
    texts, stale = {}, []
    for doc, pattern, new in wanted:
        if doc not in texts:
            with open(os.path.join(ROOT, doc), encoding="utf-8") as f:
                texts[doc] = f.read()
        found = re.findall(pattern, texts[doc], re.S)
        if len(found) != 1:
            sys.exit(f"{doc}: {len(found)} passages match /{pattern[:60]}.../, not one: the "
                     f"document was edited around it; mend the pattern")
        if found[0] != new:
            stale.append(f"{doc}: {new[:70].splitlines()[0]}...")
            texts[doc] = re.sub(pattern, lambda m: new, texts[doc], flags=re.S)
    if check:
        if stale:
            sys.exit("out of date (scripts/refresh-fidelity-prose.py rewrites them):\n  " +
                     "\n  ".join(stale))
        print(f"{len(wanted)} passages are what the committed tables give")
        return
    # What is written must be found again, whole, by the next run (and by --check): a passage
    # wrapped so that its pattern no longer matches it is refused here, before anything is written.
    for doc, pattern, new in wanted:
        if re.findall(pattern, texts[doc], re.S) != [new]:
            sys.exit(f"{doc}: the rewritten passage would not be found again by "
                     f"/{pattern[:60]}.../: mend the pattern; nothing was written")
    for doc, text in texts.items():
        temporary = os.path.join(ROOT, doc + ".tmp")
        with open(temporary, "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(temporary, os.path.join(ROOT, doc))
    print(f"{len(stale)} of {len(wanted)} passages rewritten")


if __name__ == "__main__":
    main()
