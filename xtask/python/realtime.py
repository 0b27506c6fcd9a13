"""Real-time factor of FlexiLoco through fmpy's simulate_fmu, beside fmpy's own per-step cost.

Usage: python realtime.py FlexiLoco.fmu LinearOscillator.fmu
FlexiLoco runs 20 s on its default track (entry straight, transition, 300 m arc at 60 km/h)
at communication steps of 10 ms and 1 ms. LinearOscillator (a trivial FMU) runs the same
steps in the same run: its wall time is fmpy's own floor, which caps the real-time factor of
any model; the ratio FlexiLoco / floor is printed beside it. First, what every simulate_fmu
run pays before its first step: reading FlexiLoco's model description and fmi2Instantiate
(median of five, the library loaded afresh each time as simulate_fmu does).
"""

import os
import shutil
import statistics
import sys
import tempfile
import time

# numpy's OpenBLAS keeps worker threads that spin after use; on a 2-core machine they took
# 8 % of the samples and 15 % of the wall time of FlexiLoco's 10 ms run (0.19 against
# 0.165 s). The FMU is single-threaded: measure it without them (before numpy is imported).
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

from fmpy import extract, read_model_description, simulate_fmu  # noqa: E402
from fmpy.fmi2 import FMU2Slave  # noqa: E402

STOP = 20.0
# What a user typically records: guiding and wheel force, a position, γ, the distance.
OUTPUTS = ["wheel[1,2].Y", "wheel[1,2].Q", "wheelset[1].y", "bogie[1].gamma", "s"]


def wall(unzipped, step, output):
    t0 = time.perf_counter()
    r = simulate_fmu(unzipped, stop_time=STOP, step_size=step, output_interval=step,
                     output=output, validate=False)
    return time.perf_counter() - t0, len(r)


def start_up(unzipped, times=5):
    """Median wall times [s] of reading the model description and of fmi2Instantiate."""
    reads, instantiations = [], []
    for _ in range(times):
        t0 = time.perf_counter()
        md = read_model_description(unzipped, validate=False)
        reads.append(time.perf_counter() - t0)
        slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                          modelIdentifier=md.coSimulation.modelIdentifier, instanceName="x")
        t0 = time.perf_counter()
        slave.instantiate()
        instantiations.append(time.perf_counter() - t0)
        slave.freeInstance()
    return statistics.median(reads), statistics.median(instantiations)


def main(loco, oscillator):
    print(f"simulate_fmu, {STOP:.0f} s simulated (wall time, real-time factor); the floor is "
          "LinearOscillator (a trivial FMU) stepped the same way in the same run")
    dirs = [extract(f, tempfile.mkdtemp()) for f in (loco, oscillator)]
    try:
        read, instantiate = start_up(dirs[0])
        print(f"  FlexiLoco before the first step: model description {read * 1e3:.1f} ms, "
              f"fmi2Instantiate {instantiate * 1e3:.1f} ms")
        for step in (1e-2, 1e-3):
            floor, n = wall(dirs[1], step, ["x"])
            w, _ = wall(dirs[0], step, OUTPUTS)
            print(f"  {step * 1e3:.0f} ms ({n} communication points): FlexiLoco {w:.3f} s wall, "
                  f"{STOP / w:.1f}x real time; floor {floor:.3f} s, {STOP / floor:.0f}x "
                  f"({floor / n * 1e6:.1f} µs per step); FlexiLoco / floor = {w / floor:.2f}")
    finally:
        for d in dirs:
            shutil.rmtree(d, ignore_errors=True)


if __name__ == "__main__":
    main(*sys.argv[1:3])
