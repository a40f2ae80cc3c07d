#!/usr/bin/python3
"""scripts/refresh-fidelity-prose.py on the committed tables and on altered copies of them.

  test_fidelity_prose.py SOURCE_DIR

The committed prose passes --check; a table whose number changed makes --check fail naming the
document; a table that no longer supports a sentence's words (triangles' J_50 no longer resolved
below squares') makes the script stop naming that claim, in --check and when rewriting, and
leaves the documents as they were; at the study's planned 200 runs a point the prose takes its
final form (no "so far"), in a private copy of the documents.
"""
import csv
import os
import shutil
import subprocess
import sys
import tempfile

root = sys.argv[1]
script = os.path.join(root, "scripts", "refresh-fidelity-prose.py")
tables = os.path.join(root, "docs", "fidelity", "confirm")
failures = []


def run(*args):
    return subprocess.run([sys.executable, script, *args], capture_output=True, text=True)


def expect(ok, what):
    if not ok:
        failures.append(what)


def edited_tables(name, edit):
    """A copy of the tables with `name`'s rows changed in place by edit(rows)."""
    copy = tempfile.mkdtemp(prefix="fidelity_prose_")
    for f in os.listdir(tables):
        if f.endswith(".csv"):
            shutil.copy(os.path.join(tables, f), copy)
    path = os.path.join(copy, name)
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    edit(rows)
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()), lineterminator="\n")
        w.writeheader()
        w.writerows(rows)
    return copy


def altered(name, match, changes):
    """A copy of the tables with cells of one row changed ({column: value})."""
    def edit(rows):
        hit = [r for r in rows if all(r[k] == v for k, v in match.items())]
        assert len(hit) == 1, (name, match, len(hit))
        hit[0].update(changes)
    return edited_tables(name, edit)


docs = {d: open(os.path.join(root, d), encoding="utf-8").read()
        for d in ("README.md", os.path.join("docs", "fidelity.md"))}

r = run("--check")
expect(r.returncode == 0, f"the committed prose fails --check: {r.stdout}{r.stderr}")

stale = altered("study.csv", {"arm": "restitution-0", "shape": "hexagon"}, {"J_50": "0.5"})
r = run("--check", "--tables", stale)
expect(r.returncode == 1 and "docs/fidelity.md" in r.stderr and "README.md" in r.stderr,
       f"a changed J_50 is not reported by --check: {r.returncode} {r.stderr}")

unsupported = altered("study_shapes.csv", {"arm": "restitution-0", "sweep": "triangle-square-5.5",
                                           "N": "50"}, {"high": "0.01"})
for args in (["--check"], []):
    r = run(*args, "--tables", unsupported)
    expect(r.returncode == 1 and "triangles stay below squares at J_50" in r.stderr,
           f"{args}: an unsupported claim does not stop the script: {r.returncode} {r.stderr}")

# At the study's planned runs a point the prose is rewritten in its final form: no "so far", no
# "not done yet", and what was written passes --check. It runs in a private copy of the documents
# (the script rewrites the documents beside it), on tables whose restitution arm is complete.
sandbox = tempfile.mkdtemp(prefix="fidelity_prose_root_")
for d in ("scripts", "docs", os.path.join("assets", "studies")):
    os.makedirs(os.path.join(sandbox, d), exist_ok=True)
for f in ("scripts/refresh-fidelity-prose.py", "README.md", "docs/fidelity.md",
          "assets/studies/fidelity-confirm.json"):
    shutil.copy(os.path.join(root, f), os.path.join(sandbox, f))
def arm_at(runs):
    """A copy of the tables whose restitution arm has run `runs` at every point."""
    def edit(rows):
        for row in rows:
            if row["arm"] == "restitution-0":
                row["runs"] = str(runs)
    return edited_tables("study.csv", edit)


complete = arm_at(200)
sandboxed = os.path.join(sandbox, "scripts", "refresh-fidelity-prose.py")
r = subprocess.run([sys.executable, sandboxed, "--tables", complete], capture_output=True,
                   text=True)
expect(r.returncode == 0, f"the complete arm's prose is not written: {r.stdout}{r.stderr}")
final = {d: open(os.path.join(sandbox, d), encoding="utf-8").read()
         for d in ("README.md", os.path.join("docs", "fidelity.md"))}
readme_passage = final["README.md"].split("from disks. With the restitution threshold")[1][:600]
expect("over the confirmation's full 200 runs" in readme_passage and
       "not done yet" not in readme_passage and "so far" not in readme_passage,
       f"the README's passage still reads as unfinished: {readme_passage}")
for phrase in ("at the other four points: 200 runs each.**",
               "restitution threshold at 0: 200 runs each.**", "Both arms are complete (below).",
               "the restitution arm has 200 of 200 at\nevery point",
               "at the arm's full 200 runs disks' shift is"):
    expect(phrase in final[os.path.join("docs", "fidelity.md")],
           f"docs/fidelity.md lacks the complete arm's {phrase!r}")
r = subprocess.run([sys.executable, sandboxed, "--check", "--tables", complete],
                   capture_output=True, text=True)
expect(r.returncode == 0, f"the complete arm's prose fails --check: {r.stdout}{r.stderr}")
r = run("--check", "--tables", arm_at(201))
expect(r.returncode == 1 and "more than the study's 200" in r.stderr,
       f"more runs than the study plans are not refused: {r.returncode} {r.stderr}")

# The knob's shifts of J_15 at D = 3.5, disks' minus heptagons': resolved with heptagons moving
# more (towards the paper's heptagons below disks) is a finding for a person to write up.
towards_paper = altered("study_differences.csv", {"arm": "restitution-0", "N": "15",
                                                  "first_shape": "disk", "first_aperture": "3.5",
                                                  "second_shape": "heptagon",
                                                  "second_aperture": "3.5"},
                        {"difference": "0.1", "low": "0.01", "high": "0.2"})
r = run("--check", "--tables", towards_paper)
expect(r.returncode == 1 and "lower heptagons' J_15 at D = 3.5 more than disks'" in r.stderr,
       f"heptagons moving more than disks does not stop the script: {r.returncode} {r.stderr}")

r = run("--tables")
expect(r.returncode == 2 and "unknown arguments" in r.stderr, f"bad arguments: {r.stderr}")

for d, text in docs.items():
    expect(open(os.path.join(root, d), encoding="utf-8").read() == text, f"{d} was changed")

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
