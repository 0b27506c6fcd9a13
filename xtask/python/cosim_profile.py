"""The workload of `cargo xtask profile --case coupled`: the coupled system of an .ssp archive
(its default experiment) in libcosim at 10 ms communication steps, no observer, to STOP
seconds.

Usage: python cosim_profile.py FlexiLocoOnTrack.ssp STOP
"""

import sys

from flexiloco import libcosim

STEP = 0.01


def main(archive, stop):
    execution = libcosim.Execution(archive, STEP, {}).execution
    if not execution.simulate_until(round(float(stop) * 1e9)):
        raise SystemExit(f"libcosim stopped early: {execution.status()}")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    main(*sys.argv[1:])
