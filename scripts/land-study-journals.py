#!/usr/bin/python3
"""Copies a resumed study's grown journals back into the committed study directory, after checking
that they only grew.

  scripts/land-study-journals.py SOURCE [--into DIR] [--dry-run]

  SOURCE      a copy of the committed study directory that `clogbox study ... --resume` went on in
  --into DIR  the committed study directory (default: docs/fidelity/confirm)
  --dry-run   check and report, copy nothing

A confirmation runs across sittings in a copy of its committed directory; its journals are copied
back when a round is finished. The committed journals are the record every table and figure of the
docs is drawn from, so a copy that would rewrite one is refused: each sweep's runs.csv under SOURCE
must begin with the committed runs.csv byte for byte and end with a whole line, and its batch.json
must hold the same configuration, shapes, apertures, shard and seed rule (its runs may only grow). A sweep with a clogbox.lock is refused too: held, a
batch is still writing it; stale, a batch was killed there and its summary may lag its journal. Every sweep is checked before anything is copied: either all the
grown sweeps land or none does (exit 1, naming the sweep and why). Bad arguments exit 2.

What lands of a sweep is the files the committed sweep holds (runs.csv, summary.csv,
distribution.csv, batch.json, metadata.json), never the lock. Afterwards run
scripts/refresh-doc-blocks.py and scripts/refresh-fidelity-prose.py, whose output the tests check.
"""
import csv
import fcntl
import io
import json
import os
import shutil
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
USAGE = "usage: land-study-journals.py SOURCE [--into DIR] [--dry-run]"


class Refused(Exception):
    pass


def sweeps_under(directory):
    """Each directory holding a runs.csv, relative to `directory`, in a stable order."""
    found = []
    for base, _, names in os.walk(directory):
        if "runs.csv" in names:
            found.append(os.path.relpath(base, directory))
    return sorted(found)


def read_bytes(path):
    with open(path, "rb") as f:
        return f.read()


def points(journal):
    """Runs per (shape, aperture) of a journal's text."""
    counts = {}
    for row in csv.DictReader(io.StringIO(journal.decode("utf-8"))):
        if row["avalanche"] == "0":
            key = (row["shape"], row["aperture"])
            counts[key] = counts.get(key, 0) + 1
    return counts


def is_held(lock):
    """Whether a running clogbox holds the advisory lock (it releases it however it exits)."""
    with open(lock, "rb") as f:
        try:
            fcntl.flock(f, fcntl.LOCK_SH | fcntl.LOCK_NB)
        except BlockingIOError:
            return True
        fcntl.flock(f, fcntl.LOCK_UN)
        return False


def same_setup(old_path, new_path):
    """Same configuration, shapes, apertures, shard and seed rule; the runs may only grow."""
    old, new = json.loads(read_bytes(old_path)), json.loads(read_bytes(new_path))
    old_sweep, new_sweep = dict(old.get("sweep", {})), dict(new.get("sweep", {}))
    old_runs, new_runs = old_sweep.pop("runs", 0), new_sweep.pop("runs", 0)
    return (old_sweep == new_sweep and new_runs >= old_runs and
            all(old.get(k) == new.get(k) for k in ("config", "shard", "seed_rule")))


def check(sweep, committed, source):
    """The files of `sweep` to copy (empty when it did not grow); raises Refused."""
    here, there = os.path.join(committed, sweep), os.path.join(source, sweep)
    if not os.path.isdir(there):
        raise Refused(f"{sweep}: not in {source}")
    lock = os.path.join(there, "clogbox.lock")
    if os.path.exists(lock):
        raise Refused(f"{sweep}: {lock} is there: " + (
            "a batch is writing the journal; let it finish" if is_held(lock) else
            "left by a batch that was killed, so its summary may not match its journal; "
            "resume it (or run clogbox stats on it) first"))
    old, new = read_bytes(os.path.join(here, "runs.csv")), read_bytes(os.path.join(there, "runs.csv"))
    if not new.startswith(old):
        raise Refused(f"{sweep}: runs.csv does not begin with the committed journal (an earlier "
                      "line differs or is missing)")
    if new and not new.endswith(b"\n"):
        raise Refused(f"{sweep}: runs.csv ends inside a line (copied while a run was written?)")
    if new == old:
        return []
    files = sorted(f for f in os.listdir(here) if os.path.isfile(os.path.join(here, f)))
    missing = [f for f in files if not os.path.isfile(os.path.join(there, f))]
    if missing:
        raise Refused(f"{sweep}: {', '.join(missing)} missing in {there}")
    if "batch.json" in files and not same_setup(os.path.join(here, "batch.json"),
                                                os.path.join(there, "batch.json")):
        raise Refused(f"{sweep}: batch.json's configuration, sweep or shard differs from the "
                      "committed one (or its runs went down)")
    return files


def main(argv):
    args, into, dry = [], os.path.join(ROOT, "docs", "fidelity", "confirm"), False
    i = 0
    while i < len(argv):
        a = argv[i]
        if a == "--into" and i + 1 < len(argv):
            into, i = argv[i + 1], i + 2
            continue
        if a == "--dry-run":
            dry = True
        elif a.startswith("-"):
            print(f"land-study-journals: unknown option '{a}'\n{USAGE}", file=sys.stderr)
            return 2
        else:
            args.append(a)
        i += 1
    if len(args) != 1:
        print(f"land-study-journals: one SOURCE directory expected, got {len(args)}\n{USAGE}",
              file=sys.stderr)
        return 2
    source = args[0]
    for name, d in (("SOURCE", source), ("--into", into)):
        if not os.path.isdir(d):
            print(f"land-study-journals: {name} '{d}' is not a directory", file=sys.stderr)
            return 2
    sweeps = sweeps_under(into)
    if not sweeps:
        print(f"land-study-journals: no journal (runs.csv) under '{into}'", file=sys.stderr)
        return 2
    try:
        plan = [(s, check(s, into, source)) for s in sweeps]
    except Refused as why:
        print(f"land-study-journals: refused, nothing copied: {why}", file=sys.stderr)
        return 1
    for sweep, files in plan:
        if not files:
            print(f"{sweep}: unchanged")
            continue
        before = points(read_bytes(os.path.join(into, sweep, "runs.csv")))
        after = points(read_bytes(os.path.join(source, sweep, "runs.csv")))
        grown = ", ".join(f"{shape} D={d} {before.get((shape, d), 0)} -> {n}"
                          for (shape, d), n in sorted(after.items()))
        print(f"{sweep}: {grown}")
        if not dry:
            for f in files:
                shutil.copyfile(os.path.join(source, sweep, f), os.path.join(into, sweep, f))
    if not dry and any(files for _, files in plan):
        print("next: scripts/refresh-doc-blocks.py CLOGBOX, then scripts/refresh-fidelity-prose.py")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
