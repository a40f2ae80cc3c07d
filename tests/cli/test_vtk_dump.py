#!/usr/bin/python3
"""State dumps read back with VTK itself (Debian's python3-vtk9), as ParaView would read them.

Usage: test_vtk_dump.py CLOGBOX TMPDIR. Runs `clogbox run --dump` and `clogbox batch --dump` on a
small silo and checks, frame by frame: the grains still in the silo, each outline's vertex count
for its shape, the cell fields and their components, passed grains below the base, the arch
grains of the clog frame against the run's own arch, the .pvd's frames and times, the walls.
Exits 77 (ctest's skip) with a message when VTK's Python module cannot be imported.
"""
import json
import math
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

try:
    from vtkmodules.vtkIOXML import vtkXMLFileReadTester, vtkXMLPolyDataReader
except ImportError as e:
    print(f"SKIP: VTK's Python module is not importable ({e}); Debian: apt-get install python3-vtk9")
    sys.exit(77)

SILO = ["--grains", "150", "--width", "10", "--height", "25", "--clog-timeout", "1"]
VERTICES = {"disk": 32, "triangle": 3, "square": 4, "pentagon": 5, "hexagon": 6}
FIELDS = {"id": 1, "velocity": 3, "angular_velocity": 1, "angle": 1, "contacts": 1, "passed": 1,
          "in_arch": 1}
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


def clogbox(*args):
    p = subprocess.run([CLOGBOX, *args], capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"clogbox {' '.join(args)} exited {p.returncode}: {p.stderr}")
    return p.stdout


def read_polydata(path):
    r = vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    check(r.GetErrorCode() == 0, f"{path}: VTK reports error {r.GetErrorCode()}")
    return r.GetOutput()


def values(data, name):
    a = data.GetArray(name)
    return [a.GetTuple(i) for i in range(a.GetNumberOfTuples())]


def field(poly, name):
    return poly.GetFieldData().GetArray(name).GetTuple1(0)


def read_series(d):
    """The .pvd's (time, file) list, checked against the directory's frames."""
    tester = vtkXMLFileReadTester()
    tester.SetFileName(os.path.join(d, "states.pvd"))
    check(tester.TestReadFile() == 1 and tester.GetFileDataType() == "Collection",
          f"{d}/states.pvd is not a VTK XML collection")
    root = ET.parse(os.path.join(d, "states.pvd")).getroot()
    series = [(float(s.get("timestep")), s.get("file")) for s in root.iter("DataSet")]
    on_disk = sorted(f for f in os.listdir(d) if f.startswith("step_") and f.endswith(".vtp"))
    check(sorted(f for _, f in series) == on_disk, f"{d}: the .pvd lists {len(series)} frames, "
          f"the directory holds {len(on_disk)}")
    times = [t for t, _ in series]
    check(all(a < b for a, b in zip(times, times[1:])), f"{d}: times not increasing: {times}")
    check(not [f for f in os.listdir(d) if ".tmp" in f], f"{d}: temporary files left")
    return series


def check_frame(path, shape, grains, t):
    """One frame's grains; returns (cells, passed flags, in_arch ids)."""
    poly = read_polydata(path)
    n = poly.GetNumberOfCells()
    check(abs(field(poly, "TimeValue") - t) < 1e-9, f"{path}: TimeValue {field(poly, 'TimeValue')} "
          f"vs the .pvd's {t}")
    check(int(field(poly, "grains_total")) == grains, f"{path}: grains_total")
    cd = poly.GetCellData()
    for name, comps in FIELDS.items():
        a = cd.GetArray(name)
        check(a is not None and a.GetNumberOfComponents() == comps and a.GetNumberOfTuples() == n,
              f"{path}: cell array {name} missing or not {comps} x {n}")
    passed = [int(v[0]) for v in values(cd, "passed")]
    # Grains still in the silo: every grain but those the aperture let through.
    check(passed.count(0) == grains - int(field(poly, "grains_passed")),
          f"{path}: {passed.count(0)} grains in the silo, {grains} - {field(poly, 'grains_passed')}")
    ids = [int(v[0]) for v in values(cd, "id")]
    check(len(set(ids)) == n and all(0 <= i < grains for i in ids), f"{path}: grain ids")
    g = 980.0  # g in d/s^2 (9.8 m/s^2, d = 1 cm): nothing falls faster than from 40 d up
    for v in values(cd, "velocity"):
        check(all(map(math.isfinite, v)) and v[2] == 0 and math.hypot(v[0], v[1]) < math.sqrt(
            2 * g * 40), f"{path}: implausible velocity {v}")
    check(all(c[0] >= 0 for c in values(cd, "contacts")), f"{path}: negative contacts")
    for i in range(n):
        cell = poly.GetCell(i)
        k = cell.GetNumberOfPoints()
        check(k == VERTICES[shape], f"{path}: grain {ids[i]} has {k} vertices, not {VERTICES[shape]}")
        pts = [poly.GetPoint(cell.GetPointId(j)) for j in range(k)]
        cy = sum(p[1] for p in pts) / k  # a regular polygon's vertices average to its centre
        check((cy < 0) == bool(passed[i]), f"{path}: grain {ids[i]} centre y = {cy}, passed "
              f"{passed[i]}")
    arch = sorted(ids[i] for i, v in enumerate(values(cd, "in_arch")) if v[0] == 1)
    return poly, passed, arch


def check_walls(d, aperture):
    w = read_polydata(os.path.join(d, "walls.vtp"))
    parts = [int(v[0]) for v in values(w.GetCellData(), "part")]
    check(sorted(parts) == [1, 1, 2, 2, 3, 3], f"{d}/walls.vtp parts {parts}")
    edges = sorted(w.GetPoint(w.GetCell(i).GetPointId(0))[0] for i, p in enumerate(parts) if p == 3)
    check(all(abs(a - b) < 1e-5 for a, b in zip(edges, [5 - aperture / 2, 5 + aperture / 2])),
          f"{d}/walls.vtp aperture edges at {edges}")


def check_run():
    d = os.path.join(TMP, "run")
    args = ["run", "--shape", "square", "--aperture", "2.5", "--seed", "3", *SILO, "--compact"]
    plain = json.loads(clogbox(*args))
    dumped = json.loads(clogbox(*args, "--dump", d, "--dump-every", "250", "--dump-at", "clog"))
    for k in ("outcome", "s", "state_hash", "arch"):
        check(dumped.get(k) == plain.get(k), f"run: {k} differs with --dump: {dumped.get(k)} vs "
              f"{plain.get(k)}")
    check(plain["outcome"] == "clogged", f"run: the test silo should clog, got {plain['outcome']}")
    series = read_series(d)
    dt = series[1][0] / 250
    for t, f in series:
        check(f == "step_%08d.vtp" % round(t / dt), f"run: {f} at t = {t}")
        poly, passed, arch = check_frame(os.path.join(d, f), "square", 150, t)
        last = f == series[-1][1]
        check(arch == (sorted(plain["arch"]["grains"]) if last else []),
              f"run: {f}: in_arch grains {arch}")
        if t == 0:
            check(poly.GetNumberOfCells() == 150 and sum(passed) == 0, "run: open frame grains")
            check(all(v == (0, 0, 0) for v in values(poly.GetCellData(), "velocity")),
                  "run: the opening starts from rest")
    check(int(field(poly, "grains_passed")) == plain["s"], "run: last frame's grains_passed vs s")
    check(len(arch) == len(plain["arch"]["grains"]) > 0, "run: arch size")
    check_walls(d, 2.5)


def check_batch():
    d = os.path.join(TMP, "batch-vtk")
    clogbox("batch", "--shapes", "disk,triangle", "--apertures", "2.5", "--runs", "2", *SILO,
            "--out", os.path.join(TMP, "batch"), "--dump", d, "--dump-at", "open,clog", "--quiet")
    with open(os.path.join(TMP, "batch", "runs.csv")) as f:
        header = f.readline().strip().split(",")
        runs = [dict(zip(header, line.strip().split(","))) for line in f]
    check(len(runs) == 4, f"batch: {len(runs)} journal lines")
    for r in runs:
        sub = os.path.join(d, f"{r['shape']}_D{r['aperture']}_run{r['run']}")
        series = read_series(sub)
        check(len(series) == (2 if r["outcome"] == "clogged" else 1),
              f"{sub}: {len(series)} frames for a {r['outcome']} run")
        poly, _, arch = check_frame(os.path.join(sub, series[-1][1]), r["shape"], 150,
                                    series[-1][0])
        want = int(r["arch_size"]) if r["outcome"] == "clogged" else 0
        check(len(arch) == want, f"{sub}: {len(arch)} in_arch grains, the journal's arch {want}")
        check(int(field(poly, "grains_passed")) == int(r["s"]), f"{sub}: grains_passed vs s")
        check_walls(sub, 2.5)


CLOGBOX, TMP = sys.argv[1], sys.argv[2]
shutil.rmtree(TMP, ignore_errors=True)
os.makedirs(TMP)
check_run()
check_batch()
shutil.rmtree(TMP, ignore_errors=True)
print(f"vtk dump checks: {len(failures)} failed")
sys.exit(1 if failures else 0)
