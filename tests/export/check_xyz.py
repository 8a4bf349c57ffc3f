#!/usr/bin/python3
"""Checks an extended-XYZ file written by scripts/export_xyz against the H5MD
trajectory it came from (tests/test_export_xyz.cpp). It has its own reader of
the format (the libAtoms/QUIP convention: the atom count, a comment line of
key=value pairs with Lattice, Properties and pbc, one line per atom), and
takes what is expected from h5py's reading of the trajectory and its stored
scenario; it does not import the exporter.

    check_xyz.py check XYZ TRAJ [--every K] [--frames A:B] [--unit m|nm|um]
                 [--wrap] [--mdanalysis]
        the file is TRAJ's selected frames; with --wrap every coordinate along
        a periodic axis lies in the cell and the positions are TRAJ's (which
        must then lie in the cell themselves) to within 1e-12 of the cell;
        --mdanalysis: MDAnalysis' XYZ reader gets TRAJ's positions
    check_xyz.py displace TRAJ OUT [--offset-dataset]
        OUT: a copy of TRAJ with positions moved by whole periods (x by n L,
        z by p W in 3D, and in a Lees-Edwards run y by m H with x by m Delta),
        Delta = fmod(G H t, L); with --offset-dataset Delta is another value
        per frame, stored in /observables/lees_edwards_offset
    check_xyz.py strip TRAJ DATASET OUT
        OUT: a copy of TRAJ without DATASET
"""
import argparse
import math
import shutil
import sys

import h5py
import numpy as np
import yaml

SCALE = {"m": 1.0, "nm": 1e9, "um": 1e6}


class Bad(Exception):
    pass


def parse_comment(line):
    """The key=value pairs of an extended-XYZ comment line; a value may be
    double-quoted (with spaces inside); a bare key stands for T."""
    out, i, n = {}, 0, len(line)
    while i < n:
        while i < n and line[i].isspace():
            i += 1
        if i >= n:
            break
        j = i
        while j < n and line[j] not in "= \t":
            j += 1
        key = line[i:j]
        if j >= n or line[j] != "=":
            out[key] = "T"
            i = j
            continue
        j += 1
        if j < n and line[j] == '"':
            k = line.index('"', j + 1)
            out[key] = line[j + 1:k]
            i = k + 1
        else:
            k = j
            while k < n and not line[k].isspace():
                k += 1
            out[key] = line[j:k]
            i = k
    return out


def parse_properties(spec):
    """'name:type:ncols:...' -> [(name, type, ncols)]."""
    parts = spec.split(":")
    if len(parts) % 3:
        raise Bad(f"Properties {spec!r}: not triples of name:type:ncols")
    props = []
    for k in range(0, len(parts), 3):
        name, typ, ncols = parts[k], parts[k + 1], int(parts[k + 2])
        if typ not in "SRIL" or len(typ) != 1:
            raise Bad(f"Properties: type {typ!r} of {name!r}")
        props.append((name, typ, ncols))
    return props


def convert(typ, token):
    if typ == "R":
        return float(token)
    if typ == "I":
        return int(token)
    if typ == "L":
        if token not in ("T", "F"):
            raise Bad(f"logical {token!r}")
        return token == "T"
    return token


def read_xyz(path):
    """[(comment dict, properties, {name: column array})] per frame."""
    frames = []
    with open(path) as f:
        lines = f.read().split("\n")
    if lines and lines[-1] == "":
        lines.pop()
    i = 0
    while i < len(lines):
        n = int(lines[i])
        comment = parse_comment(lines[i + 1])
        props = parse_properties(comment["Properties"])
        width = sum(c for _, _, c in props)
        rows = lines[i + 2:i + 2 + n]
        if len(rows) != n:
            raise Bad(f"{path}: frame {len(frames)} has {len(rows)} atom lines, not {n}")
        cols = {}
        table = [r.split() for r in rows]
        for r, t in enumerate(table):
            if len(t) != width:
                raise Bad(f"{path}: frame {len(frames)}, atom {r}: {len(t)} columns, not {width}")
        at = 0
        for name, typ, nc in props:
            vals = [[convert(typ, t[at + c]) for c in range(nc)] for t in table]
            dtype = {"R": float, "I": np.int64, "L": bool, "S": object}[typ]
            a = np.array(vals, dtype=dtype)
            cols[name] = a[:, 0] if nc == 1 else a
            at += nc
        frames.append((comment, props, cols))
        i += 2 + n
    return frames


def text(v):
    return v.decode() if isinstance(v, bytes) else str(v)


class Reference:
    def __init__(self, path):
        f = h5py.File(path, "r", libver="latest", swmr=True)
        a = "particles/all/"
        self.pos = f[a + "position/value"][()]
        self.vel = f[a + "velocity/value"][()]
        self.time = f[a + "position/time"][()]
        self.step = f[a + "position/step"][()]
        self.spin = f[a + "angular_velocity/value"][()] if a + "angular_velocity" in f else None
        self.agg = f[a + "aggregate/value"][()] if a + "aggregate" in f else None
        self.edges = f[a + "box/edges/value"][()] if a + "box/edges" in f else None
        self.boundary = [text(x) for x in f[a + "box"].attrs["boundary"]]
        self.scenario = yaml.safe_load(f["parameters/scenario_yaml"].asstr()[()])
        self.dimension = int(f["parameters"].attrs["model_dimension"])
        committed = f["parameters/committed"][()]
        f.close()
        self.T = len(self.pos)
        if int(committed[1]) != self.T:
            raise Bad(f"{path}: {self.T} frames but {committed[1]} committed")
        self.kind = self.scenario["domain"]["kind"]
        self.R_p = float(self.scenario["material"]["R_p"])
        domain = self.scenario["domain"]
        self.G, self.H = float(domain.get("G", 0)), float(domain.get("H", 0))

    def cell(self, k):
        c = np.array(self.edges[k], dtype=float)
        if self.kind == "lees_edwards_3d" and not c[1].any():
            c[1, 1] = float(self.scenario["domain"]["H"])  # the Lattice's y edge
        return c


def periodic_distance(a, b, L):
    d = np.abs(a - b) % L
    return np.minimum(d, L - d)


def check(a):
    ref = Reference(a.traj)
    s = SCALE[a.unit]
    want = list(range(ref.T))[a.frames][::a.every]
    frames = read_xyz(a.xyz)
    fails = []

    def expect(ok, what):
        if not ok:
            fails.append(what)

    expect(len(frames) == len(want), f"{len(frames)} frames, expected {len(want)}")
    props = "species:S:1:pos:R:3:velo:R:3:radius:R:1"
    if ref.agg is not None:
        props += ":aggregate:I:1"
    if ref.spin is not None:
        props += ":spin:R:3"
    pbc = " ".join("T" if b == "periodic" else "F" for b in ref.boundary)
    periodic = [b == "periodic" for b in ref.boundary]
    if ref.kind == "lees_edwards_3d":
        periodic = [True, True, True]  # what --wrap takes into the cell
    N = ref.pos.shape[1]
    for (comment, _, cols), k in zip(frames, want):
        tag = f"frame {k}"
        expect(len(cols["species"]) == N, f"{tag}: {len(cols['species'])} atoms, expected {N}")
        expect(comment["Properties"] == props, f"{tag}: Properties {comment['Properties']}")
        expect(comment["pbc"] == pbc, f"{tag}: pbc {comment['pbc']!r}, expected {pbc!r}")
        expect(comment.get("units") == a.unit, f"{tag}: units {comment.get('units')}")
        expect(float(comment["Time"]) == ref.time[k], f"{tag}: Time {comment['Time']}")
        expect(int(comment["Step"]) == ref.step[k], f"{tag}: Step {comment['Step']}")
        cell = ref.cell(k)
        lattice = np.array([float(x) for x in comment["Lattice"].split()]).reshape(3, 3)
        expect((lattice == cell * s).all(), f"{tag}: Lattice {lattice.tolist()}, expected "
               f"{(cell * s).tolist()}")
        expect((cols["species"] == "P").all(), f"{tag}: species other than P")
        expect((cols["radius"] == ref.R_p * s).all(), f"{tag}: radius")
        if a.wrap and ref.kind == "lees_edwards_3d":
            # Folded particles carry the image's v_x - m G H, which the
            # displaced copy's v_x + m G H gives back to rounding.
            scale = abs(ref.G * ref.H) * s
            dv = np.abs(cols["velo"] - ref.vel[k] * s).max()
            expect(dv <= 1e-12 * scale, f"{tag}: velocities differ by {dv!r}")
        else:
            expect((cols["velo"] == ref.vel[k] * s).all(), f"{tag}: velocities differ")
        if ref.agg is not None:
            expect((cols["aggregate"] == ref.agg[k]).all(), f"{tag}: aggregates differ")
        if ref.spin is not None:
            expect((cols["spin"] == ref.spin[k]).all(), f"{tag}: spins differ")
        pos = cols["pos"]
        if ref.dimension == 2:
            expect((pos[:, 2] == 0).all() and (cols["velo"][:, 2] == 0).all(),
                   f"{tag}: z not 0 in a 2D run")
        if not a.wrap:
            expect((pos == ref.pos[k] * s).all(), f"{tag}: positions differ")
            continue
        edge = np.diag(cell) * s
        for ax in range(3):
            if not periodic[ax]:
                continue
            c = pos[:, ax]
            expect(((c >= 0) & (c < edge[ax])).all(),
                   f"{tag}: axis {ax}: coordinates outside [0, {edge[ax]!r}): "
                   f"{c[(c < 0) | (c >= edge[ax])][:4].tolist()}")
            r = ref.pos[k][:, ax] * s
            if not ((r >= 0) & (r < edge[ax])).all():
                raise Bad(f"{a.traj}: {tag}: the reference positions are not in the cell")
            d = periodic_distance(c, r, edge[ax])
            expect(d.max() <= 1e-12 * edge[ax], f"{tag}: axis {ax}: wrapped positions off the "
                   f"reference by {d.max()!r}")
        for ax in range(3):
            if not periodic[ax]:
                expect((pos[:, ax] == ref.pos[k][:, ax] * s).all(),
                       f"{tag}: axis {ax} (not periodic) changed by --wrap")
    if a.mdanalysis:
        fails += check_mdanalysis(a.xyz, ref, want, s)
    if fails:
        raise Bad(f"{a.xyz}:\n  " + "\n  ".join(fails[:20]))
    print(f"{a.xyz}: {len(frames)} frames of {N} particles agree with {a.traj}")


def check_mdanalysis(path, ref, want, s):
    import warnings
    warnings.simplefilter("ignore")
    import MDAnalysis as mda
    u = mda.Universe(path, format="XYZ")
    fails = []
    if u.atoms.n_atoms != ref.pos.shape[1] or len(u.trajectory) != len(want):
        return [f"MDAnalysis: {u.atoms.n_atoms} atoms, {len(u.trajectory)} frames"]
    if set(u.atoms.names) != {"P"}:
        fails.append(f"MDAnalysis: names {set(u.atoms.names)}")
    for j, ts in enumerate(u.trajectory):
        # MDAnalysis holds float32: the file's doubles rounded to nearest.
        expected = (ref.pos[want[j]] * s).astype(np.float32)
        if not (ts.positions == expected).all():
            fails.append(f"MDAnalysis: frame {want[j]}: positions differ by "
                         f"{np.abs(ts.positions - expected).max()!r}")
    return fails


def displace(a):
    shutil.copyfile(a.traj, a.out)
    rng = np.random.default_rng(7)
    with h5py.File(a.out, "r+") as f:
        sc = yaml.safe_load(f["parameters/scenario_yaml"].asstr()[()])
        d = sc["domain"]
        le = d["kind"] == "lees_edwards_3d"
        three = int(f["parameters"].attrs["model_dimension"]) == 3
        L = float(d["L"])
        pos = f["particles/all/position/value"]
        vel = f["particles/all/velocity/value"]
        t = f["particles/all/position/time"][()]
        steps = f["particles/all/position/step"][()]
        offsets = np.zeros(len(t))
        if le:
            G, H = float(d["G"]), float(d["H"])
            offsets = np.array([math.fmod(G * H * tk, L) for tk in t])
            # The run's own offsets go: without --offset-dataset the copy has
            # none (the exporter must compute them), with it others.
            if "observables/lees_edwards_offset" in f:
                del f["observables/lees_edwards_offset"]
            if a.offset_dataset:
                # Not what the scenario gives: the exporter must read these.
                offsets = np.mod(offsets + 0.37 * L, L)
                g = f.create_group("observables/lees_edwards_offset")
                g["step"], g["time"], g["value"] = steps, t, offsets
        for k in range(len(t)):
            p = pos[k]
            n = p.shape[0]
            p[:, 0] += rng.integers(-2, 3, n) * L
            if three:
                p[:, 2] += rng.integers(-2, 3, n) * float(d["W"])
            if le:
                m = rng.integers(-2, 3, n)
                p[:, 1] += m * H
                p[:, 0] += m * offsets[k]
                v = vel[k]
                v[:, 0] += m * G * H  # the extended flow of the image m periods up
                vel[k] = v
            pos[k] = p
    print(f"{a.out}: {a.traj} displaced by whole periods")


def strip(a):
    shutil.copyfile(a.traj, a.out)
    with h5py.File(a.out, "r+") as f:
        del f[a.dataset]


def main():
    ap = argparse.ArgumentParser()
    sub = ap.add_subparsers(dest="cmd", required=True)
    c = sub.add_parser("check")
    c.add_argument("xyz")
    c.add_argument("traj")
    c.add_argument("--every", type=int, default=1)
    c.add_argument("--frames", default=":")
    c.add_argument("--unit", default="m", choices=sorted(SCALE))
    c.add_argument("--wrap", action="store_true")
    c.add_argument("--mdanalysis", action="store_true")
    d = sub.add_parser("displace")
    d.add_argument("traj")
    d.add_argument("out")
    d.add_argument("--offset-dataset", action="store_true")
    s = sub.add_parser("strip")
    s.add_argument("traj")
    s.add_argument("dataset")
    s.add_argument("out")
    a = ap.parse_args()
    try:
        if a.cmd == "check":
            lo, hi = a.frames.split(":")
            a.frames = slice(int(lo) if lo else None, int(hi) if hi else None)
            check(a)
        elif a.cmd == "displace":
            displace(a)
        else:
            strip(a)
    except Bad as e:
        sys.exit(str(e))


if __name__ == "__main__":
    main()
