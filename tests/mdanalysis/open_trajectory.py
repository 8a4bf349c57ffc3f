#!/usr/bin/python3
"""Opens a coagulum trajectory with MDAnalysis and checks what it reads against
h5py's reading of the same file and against the run's scenario.

    open_trajectory.py TRAJECTORY.h5 ATOMS FRAMES

A 2D run (/parameters@model_dimension = 2) has z = 0 and the box
[L, L/2, 2 R_p]; a 3D run (shear_cell_3d) real z and the box [L, H, W].

MDAnalysis reads the file as it is, with convert_units=False: the values are
in SI units (metres, m/s, seconds), and MDAnalysis 2.4 knows no length unit
"m" to convert from, so what it reports as Angstrom is metres here (a user
multiplies by 1e10 for Angstrom). Its default, convert_units=True, must fail
for the want of unit attributes only (ValueError), not for a unit it cannot
read (RuntimeError) or a box it refuses.
"""
# MDAnalysis (its warnings silenced), the command line, the failures: common.py
from common import H5MDReader, atoms, check, failures, finish, frames, mda, path

import h5py  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402

with h5py.File(path, "r") as f:
    pos = f["particles/all/position/value"][()]
    vel = f["particles/all/velocity/value"][()]
    times = f["particles/all/position/time"][()]
    steps = f["particles/all/position/step"][()]
    scenario = yaml.safe_load(f["parameters/scenario_yaml"].asstr()[()])
    dimension = int(f["parameters"].attrs["model_dimension"])

L = float(scenario["domain"]["L"])
R_p = float(scenario["material"]["R_p"])
if dimension == 3:
    # The 3D shear cell: L x H x W, periodic in x and z.
    box = [L, float(scenario["domain"]["H"]), float(scenario["domain"]["W"]), 90, 90, 90]
else:
    # The shear cell: L x L/2 in the plane, and 2 R_p in z for a 2D run (the
    # slab that the discs, as spheres about z = 0, fill).
    box = [L, L / 2, 2 * R_p, 90, 90, 90]
check(dimension in (2, 3), f"model_dimension {dimension}")

r = H5MDReader(path, convert_units=False)
check(r.n_atoms == atoms, f"n_atoms {r.n_atoms}, expected {atoms}")
check(r.n_frames == frames, f"n_frames {r.n_frames}, expected {frames}")
check(pos.shape == (frames, atoms, 3), f"h5py reads position/value as {pos.shape}")
for k in sorted({0, frames // 2, frames - 1}):
    ts = r[k]
    # MDAnalysis holds float32: the file's doubles rounded to nearest.
    check((ts.positions == pos[k].astype(np.float32)).all(), f"frame {k}: positions differ")
    check((ts.velocities == vel[k].astype(np.float32)).all(), f"frame {k}: velocities differ")
    check(np.allclose(ts.dimensions, box, rtol=1e-6, atol=0),
          f"frame {k}: box {ts.dimensions}, expected {box}")
    check(ts.time == times[k] and ts.data["step"] == steps[k], f"frame {k}: time or step differ")
    if dimension == 2:
        check((ts.positions[:, 2] == 0).all() and (ts.velocities[:, 2] == 0).all(),
              f"frame {k}: z components not 0 in a 2D run")
    else:
        # Real z, inside the periodic width [0, W).
        z = ts.positions[:, 2].astype(np.float64)
        check((z >= 0).all() and (z < box[2]).all(), f"frame {k}: z outside [0, W)")
        check(z.max() - z.min() > 0.5 * box[2], f"frame {k}: z not spread over the cell")
        if k > 0:
            check((ts.velocities[:, 2] != 0).any(), f"frame {k}: every v_z is 0 in a 3D run")
    # In Angstrom, as MDAnalysis' other readers give them.
    angstrom = ts.positions.astype(np.float64) * 1e10
    check(np.allclose(angstrom, pos[k] * 1e10, rtol=1e-6, atol=0), f"frame {k}: Angstrom")
r.close()

u = mda.Universe.empty(atoms, trajectory=True)
u.load_new(path, format="H5MD", convert_units=False)
check(len(u.trajectory) == frames, f"Universe: {len(u.trajectory)} frames")
u.trajectory[frames - 1]
check((u.atoms.positions == pos[-1].astype(np.float32)).all(), "Universe: last frame differs")

try:
    H5MDReader(path)
    failures.append("convert_units=True read a file without unit attributes")
except ValueError:
    pass  # no unit attributes: MDAnalysis asks for convert_units=False
except Exception as e:  # noqa: BLE001 -- anything else means the file is not as documented
    failures.append(f"convert_units=True: {type(e).__name__}: {e}")

finish()
print(f"MDAnalysis read {atoms} atoms in {frames} frames of {path}")
