#!/usr/bin/python3
"""Opens the trajectory of a lees_edwards_3d run with MDAnalysis and checks that
the Lees-Edwards image offsets stored with it are read back with each frame.

    open_lees_edwards.py TRAJECTORY.h5 ATOMS FRAMES

The file names its sheared axes on the box group (lees_edwards_axes = [1, 0]:
the images across the y faces are offset along x; lees_edwards_period = H)
and stores one offset per particle frame in /observables/lees_edwards_offset,
with the frame's step and time. MDAnalysis reads every series of /observables
into Timestep.data by frame index, so ts.data["lees_edwards_offset"] is the
offset of frame ts.frame.
"""
# MDAnalysis (its warnings silenced), the command line, the failures: common.py
from common import H5MDReader, atoms, check, finish, frames, path

import h5py  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402

with h5py.File(path, "r") as f:
    box = f["particles/all/box"]
    axes = [int(a) for a in box.attrs["lees_edwards_axes"]]
    period = float(box.attrs["lees_edwards_period"])
    pos = f["particles/all/position/value"][()]
    times = f["particles/all/position/time"][()]
    steps = f["particles/all/position/step"][()]
    g = f["observables/lees_edwards_offset"]
    offset, o_time, o_step = g["value"][()], g["time"][()], g["step"][()]
    scenario = yaml.safe_load(f["parameters/scenario_yaml"].asstr()[()])

d = scenario["domain"]
check(d["kind"] == "lees_edwards_3d", f"domain {d['kind']}")
check(axes == [1, 0], f"lees_edwards_axes {axes}, expected [1, 0]")
check(period == float(d["H"]), f"lees_edwards_period {period}, expected H = {d['H']}")
check(offset.shape == (frames,), f"offset shape {offset.shape}, expected ({frames},)")
check((o_time == times).all() and (o_step == steps).all(),
      "the offsets' times or steps are not the frames'")
L = float(d["L"])
check(((offset >= 0) & (offset < L)).all(), "an offset outside [0, L) for G > 0")

r = H5MDReader(path, convert_units=False)
check(r.n_atoms == atoms, f"n_atoms {r.n_atoms}, expected {atoms}")
check(r.n_frames == frames, f"n_frames {r.n_frames}, expected {frames}")
for k in range(frames):
    ts = r[k]
    check((ts.positions == pos[k].astype(np.float32)).all(), f"frame {k}: positions differ")
    check(ts.time == times[k], f"frame {k}: time differs")
    check(ts.data.get("lees_edwards_offset") == offset[k],
          f"frame {k}: data['lees_edwards_offset'] = {ts.data.get('lees_edwards_offset')}, "
          f"the file holds {offset[k]}")
r.close()

finish()
print(f"MDAnalysis read {atoms} atoms in {frames} frames of {path} with their offsets")
