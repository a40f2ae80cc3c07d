#!/usr/bin/python3
"""scripts/land-study-journals.py on copies of the committed confirmation.

  test_land_study_journals.py SOURCE_DIR

A journal that only grew lands with its sweep's other files and the runs it gained are reported;
a journal whose earlier line changed, one cut inside a line, a batch.json with another
configuration or shard or fewer runs, or a lock (held or stale) refuses the whole copy, and nothing of the committed
directory changes, not even the sweeps that grew correctly. Bad arguments exit 2.
"""
import fcntl
import filecmp
import json
import os
import shutil
import subprocess
import sys
import tempfile

root = sys.argv[1]
script = os.path.join(root, "scripts", "land-study-journals.py")
# Other tests read the committed directory at the same time (a report holds its clogbox.lock while
# it runs): every copy below is made from one private snapshot, taken without the locks.
confirm = os.path.join(tempfile.mkdtemp(prefix="land_journals_ref_"), "confirm")
shutil.copytree(os.path.join(root, "docs", "fidelity", "confirm"), confirm,
                ignore=shutil.ignore_patterns("clogbox.lock"))
GROWN = os.path.join("restitution-0", "heptagon-disk-small")
ALSO_GROWN = os.path.join("default", "triangle-square-5.5")
failures = []
made = []


def expect(ok, what):
    if not ok:
        failures.append(what)


def run(*args):
    return subprocess.run([sys.executable, script, *args], capture_output=True, text=True)


def edit_batch(source, sweep, change):
    """Rewrites SOURCE/sweep/batch.json after `change(batch)`."""
    path = os.path.join(source, sweep, "batch.json")
    batch = json.load(open(path))
    change(batch)
    json.dump(batch, open(path, "w"), indent=2)


def fresh():
    """(committed, source): two copies of the confirmation; source's two sweeps gained a run."""
    base = tempfile.mkdtemp(prefix="land_journals_")
    made.append(base)
    committed, source = os.path.join(base, "committed"), os.path.join(base, "source")
    shutil.copytree(confirm, committed)
    shutil.copytree(confirm, source)
    for sweep in (GROWN, ALSO_GROWN):
        path = os.path.join(source, sweep, "runs.csv")
        with open(path) as f:
            last = f.read().splitlines()[-1].split(",")
        last[2] = str(int(last[2]) + 1)  # the next run of the journal's last point
        with open(path, "a") as f:
            f.write(",".join(last) + "\n")
        with open(os.path.join(source, sweep, "summary.csv"), "a") as f:
            f.write("# written by the resumed batch\n")
        # What a resumed batch writes: the sweep's new run count.
        edit_batch(source, sweep, lambda b: b["sweep"].update(runs=b["sweep"]["runs"] + 1))
    return committed, source


def unchanged(committed):
    return not filecmp.dircmp(committed, confirm).diff_files and all(
        filecmp.cmpfiles(os.path.join(committed, s), os.path.join(confirm, s),
                         os.listdir(os.path.join(confirm, s)), shallow=False)[1] == []
        for s in (GROWN, ALSO_GROWN))


def last_point(sweep):
    """'shape D=aperture n -> n+1' for the point of the committed journal's last line."""
    lines = open(os.path.join(confirm, sweep, "runs.csv")).read().splitlines()
    shape, aperture = lines[-1].split(",")[:2]
    n = sum(1 for l in lines[1:] if l.startswith(f"{shape},{aperture},") and l.split(",")[3] == "0")
    return f"{shape} D={aperture} {n} -> {n + 1}"


# A journal that grew lands, with the sweep's summary; the report names the point that grew.
committed, source = fresh()
r = run(source, "--into", committed)
expect(r.returncode == 0, f"grown journals refused: {r.stderr}")
for sweep in (GROWN, ALSO_GROWN):
    for f in ("runs.csv", "summary.csv", "batch.json"):
        expect(filecmp.cmp(os.path.join(committed, sweep, f), os.path.join(source, sweep, f),
                           shallow=False), f"{sweep}/{f} did not land")
for sweep in (GROWN, ALSO_GROWN):
    expect(last_point(sweep) in r.stdout, f"{last_point(sweep)} is not reported: {r.stdout}")
expect(f"{os.path.join('default', 'heptagon-disk-small')}: unchanged" in r.stdout,
       f"an unchanged sweep is not reported as such: {r.stdout}")
expect(not os.path.exists(os.path.join(committed, GROWN, "clogbox.lock")), "a lock landed")

# --dry-run reports and copies nothing.
committed, source = fresh()
r = run(source, "--into", committed, "--dry-run")
expect(r.returncode == 0 and last_point(GROWN) in r.stdout and unchanged(committed),
       f"--dry-run copied or did not report: {r.returncode} {r.stdout}")


def refused(alter, expected_words, what):
    committed, source = fresh()
    alter(source)
    r = run(source, "--into", committed)
    expect(r.returncode == 1, f"{what}: exit {r.returncode}, 1 expected ({r.stderr})")
    expect(all(w in r.stderr for w in expected_words), f"{what}: message '{r.stderr.strip()}'")
    expect(unchanged(committed), f"{what}: the committed directory changed")


def rewrite_earlier_line(source):
    path = os.path.join(source, GROWN, "runs.csv")
    lines = open(path).read().splitlines(keepends=True)
    lines[5] = lines[5].replace(",clogged,", ",escaped,", 1) if ",clogged," in lines[5] \
        else lines[5].replace(",", ";", 1)
    open(path, "w").writelines(lines)


def cut_inside_a_line(source):
    path = os.path.join(source, GROWN, "runs.csv")
    text = open(path).read()
    open(path, "w").write(text[:-20])


def other_configuration(source):
    edit_batch(source, GROWN, lambda b: b["config"].update(friction=0.6))


def fewer_runs(source):
    edit_batch(source, GROWN, lambda b: b["sweep"].update(runs=b["sweep"]["runs"] - 2))


def another_shard(source):
    edit_batch(source, GROWN, lambda b: b.update(shard={"index": 1, "count": 2}))


def stale_lock(source):
    open(os.path.join(source, GROWN, "clogbox.lock"), "w").write("pid 1 batch\n")


refused(rewrite_earlier_line, [GROWN, "does not begin with the committed journal"],
        "an earlier line rewritten")
refused(cut_inside_a_line, [GROWN, "ends inside a line"], "a journal cut inside a line")
refused(other_configuration, [GROWN, "configuration"], "another configuration")
refused(fewer_runs, [GROWN, "runs went down"], "a sweep's runs went down")
refused(another_shard, [GROWN, "shard"], "another shard")
refused(stale_lock, [GROWN, "killed"], "a stale lock")

# A lock that a running process holds.
committed, source = fresh()
lock = open(os.path.join(source, GROWN, "clogbox.lock"), "w")
fcntl.flock(lock, fcntl.LOCK_EX)
r = run(source, "--into", committed)
expect(r.returncode == 1 and "is writing" in r.stderr and unchanged(committed),
       f"a held lock: exit {r.returncode}, '{r.stderr.strip()}'")
lock.close()

for args, words in (([], "one SOURCE"), ([source, "--bogus"], "--bogus"),
                    ([os.path.join(source, "nowhere")], "is not a directory"),
                    ([source, "--into", source + "/default/heptagon-disk-small/runs.csv"],
                     "is not a directory")):
    r = run(*args)
    expect(r.returncode == 2 and words in r.stderr, f"{args}: exit {r.returncode}, '{r.stderr}'")

shutil.rmtree(os.path.dirname(confirm))
for base in made:
    shutil.rmtree(base)
for f in failures:
    print("FAILED:", f)
sys.exit(1 if failures else 0)
