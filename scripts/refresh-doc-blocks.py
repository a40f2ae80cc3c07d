#!/usr/bin/python3
"""Re-runs every study report and plan block, and every validate plan block, of the docs on the
committed journals.

  scripts/refresh-doc-blocks.py [CLOGBOX]     (default: build/headless/clogbox)

After a study's journals under docs/fidelity/ have grown (a confirmation resumed with
`clogbox study ... --resume` and copied back), the tables that README.md, docs/cli.md and
docs/fidelity.md show under a `$ clogbox study ... --report` or `... --plan` line (or a
`$ clogbox validate ... --plan` line, after a validate run's journal grew) are out of date;
tests/cli/test_cli_fidelity_journals.cpp fails until they are the program's output again. This
script puts that output in place, block by block. A block cut short with a last line `...` stays
cut after the same line. None of these commands simulates anything: they read the journals.

Files a report writes beside the journals that were not there before (its figure, study.png, and
pair tables a directory does not keep) are removed again, so the tree holds what it held plus the
new tables. A document is rewritten only when every one of its blocks ran; a command that fails
stops the script with its message and exit status 1, and no document is left half-updated.
"""
import os
import shlex
import subprocess
import sys

DOCS = ("README.md", "docs/cli.md", "docs/fidelity.md")


def is_refreshable(line):
    """A study's report or plan, or validate's plan: they read journals and simulate nothing."""
    words = line.split()
    if line.startswith("$ clogbox study "):
        return "--report" in words or "--plan" in words
    return line.startswith("$ clogbox validate ") and "--plan" in words


def out_dir(words):
    return words[words.index("--out") + 1] if "--out" in words else None


def files_under(directory):
    found = set()
    for base, _, names in os.walk(directory):
        found.update(os.path.join(base, n) for n in names)
    return found


def run(clogbox, line):
    words = shlex.split(line[len("$ clogbox "):])
    directory = out_dir(words)
    before = files_under(directory) if directory else set()
    result = subprocess.run([clogbox] + words, capture_output=True, text=True)
    for path in (files_under(directory) if directory else set()) - before:
        os.remove(path)
    if result.returncode != 0:
        sys.exit(f"{line}\n  exit {result.returncode}: {result.stderr.strip()}")
    return result.stdout.rstrip("\n").split("\n")


def refresh(doc, clogbox):
    lines = open(doc, encoding="utf-8").read().split("\n")
    changed = 0
    i = 0
    while i < len(lines):
        if not is_refreshable(lines[i]):
            i += 1
            continue
        end = i + 1
        while end < len(lines) and not lines[end].startswith("```"):
            end += 1
        if end == len(lines):
            sys.exit(f"{doc}:{i + 1}: the block under this command never closes")
        old = lines[i + 1:end]
        new = run(clogbox, lines[i])
        if len(old) >= 2 and old[-1] == "...":
            keep = old[-2]
            if keep not in new:
                sys.exit(f"{doc}:{i + 1}: the cut block's last line is no longer printed:\n  {keep}")
            new = new[:new.index(keep) + 1] + ["..."]
        if new != old:
            changed += 1
            lines[i + 1:end] = new
        i += 1 + len(new) + 1
    if changed:
        temporary = doc + ".tmp"
        with open(temporary, "w", encoding="utf-8") as f:
            f.write("\n".join(lines))
        os.replace(temporary, doc)
    return changed


def main():
    if len(sys.argv) > 2:
        sys.exit(__doc__.split("\n\n")[1])
    clogbox = os.path.abspath(sys.argv[1] if len(sys.argv) == 2 else "build/headless/clogbox")
    if not os.access(clogbox, os.X_OK):
        sys.exit(f"no clogbox program at {clogbox}: build it (scripts/build.sh) or name it")
    os.chdir(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    for doc in DOCS:
        print(f"{doc}: {refresh(doc, clogbox)} block(s) changed")


if __name__ == "__main__":
    main()
