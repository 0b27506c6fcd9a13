"""Real-time factor of FlexiLoco through fmpy's simulate_fmu, beside fmpy's own per-step cost.

Usage: python realtime.py FlexiLoco.fmu LinearOscillator.fmu
FlexiLoco runs 20 s on its default track (entry straight, transition, 300 m arc at 60 km/h)
at communication steps of 10 ms and 1 ms. LinearOscillator (a trivial FMU) runs the same
number of 1 ms steps: its wall time per step is fmpy's overhead, which caps the real-time
factor of any model at 1 ms stepping.
"""

import os
import shutil
import sys
import tempfile
import time

# numpy's OpenBLAS keeps worker threads that spin after use; on a 2-core machine they took
# 8 % of the samples and 15 % of the wall time of FlexiLoco's 10 ms run (0.19 against
# 0.165 s). The FMU is single-threaded: measure it without them (before numpy is imported).
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

from fmpy import extract, simulate_fmu  # noqa: E402

STOP = 20.0


def wall(unzipped, step, output):
    t0 = time.perf_counter()
    r = simulate_fmu(unzipped, stop_time=STOP, step_size=step, output_interval=step,
                     output=output, validate=False)
    return time.perf_counter() - t0, len(r)


def main(loco, oscillator):
    print(f"simulate_fmu, {STOP:.0f} s simulated (wall time, real-time factor)")
    dirs = [extract(f, tempfile.mkdtemp()) for f in (loco, oscillator)]
    try:
        trivial, n = wall(dirs[1], 1e-3, ["x"])
        per_step = trivial / n
        print(f"  LinearOscillator, 1 ms: {trivial:.2f} s for {n} steps: fmpy overhead "
              f"{per_step * 1e6:.1f} µs per step (caps 1 ms stepping at "
              f"{1e-3 / per_step:.0f}x real time)")
        outputs = ["wheel[1,2].Y", "wheel[1,2].Q", "wheelset[1].y", "bogie[1].gamma", "s"]
        for step in (1e-2, 1e-3):
            w, n = wall(dirs[0], step, outputs)
            print(f"  FlexiLoco, {step * 1e3:.0f} ms: {w:.2f} s wall, {STOP / w:.1f}x real time "
                  f"({n} communication points)")
    finally:
        for d in dirs:
            shutil.rmtree(d, ignore_errors=True)


if __name__ == "__main__":
    main(*sys.argv[1:3])
