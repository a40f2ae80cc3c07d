#!/usr/bin/python3
"""scripts/refresh-fidelity-prose.py on the committed tables and on altered copies of them.

  test_fidelity_prose.py SOURCE_DIR

The committed prose passes --check; a table whose number changed makes --check fail naming the
document; a table that no longer supports a sentence's words (triangles' J_50 no longer resolved
below squares') makes the script stop naming that claim, in --check and when rewriting, and
leaves the documents as they were.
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


def altered(name, match, column, value):
    """A copy of the tables with one cell of one row changed."""
    copy = tempfile.mkdtemp(prefix="fidelity_prose_")
    for f in os.listdir(tables):
        if f.endswith(".csv"):
            shutil.copy(os.path.join(tables, f), copy)
    path = os.path.join(copy, name)
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    hit = [r for r in rows if all(r[k] == v for k, v in match.items())]
    assert len(hit) == 1, (name, match, len(hit))
    hit[0][column] = value
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()), lineterminator="\n")
        w.writeheader()
        w.writerows(rows)
    return copy


docs = {d: open(os.path.join(root, d), encoding="utf-8").read()
        for d in ("README.md", os.path.join("docs", "fidelity.md"))}

r = run("--check")
expect(r.returncode == 0, f"the committed prose fails --check: {r.stdout}{r.stderr}")

stale = altered("study.csv", {"arm": "restitution-0", "shape": "hexagon"}, "J_50", "0.5")
r = run("--check", "--tables", stale)
expect(r.returncode == 1 and "docs/fidelity.md" in r.stderr and "README.md" in r.stderr,
       f"a changed J_50 is not reported by --check: {r.returncode} {r.stderr}")

unsupported = altered("study_shapes.csv", {"arm": "restitution-0", "sweep": "triangle-square-5.5",
                                           "N": "50"}, "high", "0.01")
for args in (["--check"], []):
    r = run(*args, "--tables", unsupported)
    expect(r.returncode == 1 and "triangles stay below squares at J_50" in r.stderr,
           f"{args}: an unsupported claim does not stop the script: {r.returncode} {r.stderr}")

r = run("--tables")
expect(r.returncode == 2 and "unknown arguments" in r.stderr, f"bad arguments: {r.stderr}")

for d, text in docs.items():
    expect(open(os.path.join(root, d), encoding="utf-8").read() == text, f"{d} was changed")

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
