"""What the MDAnalysis checks share: MDAnalysis' warnings silenced, its H5MD
reader imported (or a clear exit where it is missing), the command line
TRAJECTORY.h5 ATOMS FRAMES, and a list of failures to report at the end."""
import sys
import warnings

warnings.simplefilter("ignore")  # MDAnalysis' own deprecation warnings

try:
    import MDAnalysis as mda  # noqa: F401 (re-exported)
    from MDAnalysis.coordinates.H5MD import H5MDReader  # noqa: F401 (re-exported)
except ImportError as e:
    sys.exit(f"MDAnalysis is not installed for /usr/bin/python3 ({e}): run scripts/setup "
             "(it installs Debian's python3-mdanalysis)")

path, atoms, frames = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)


def finish():
    if failures:
        sys.exit("\n".join(failures))
