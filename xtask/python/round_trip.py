"""Cost of one set-inputs + fmi2DoStep + get-outputs round trip through fmpy.

Usage: python round_trip.py FMU... ; prints the median and the 10 % / 90 % quantiles in µs
per FMU. All inputs are set and all outputs read each step, as a co-simulation master does.
"""

import pathlib
import shutil
import statistics
import sys
import tempfile
import time

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

STEPS = 20000
WARMUP = 1000


def measure(fmu):
    md = read_model_description(fmu)
    unzipped = extract(fmu, tempfile.mkdtemp())
    inputs = [v for v in md.modelVariables if v.causality == "input" and v.type == "Real"]
    outputs = [v.valueReference for v in md.modelVariables if v.causality == "output"]
    vin = [v.valueReference for v in inputs]
    start = [float(v.start) for v in inputs]
    slave = FMU2Slave(
        guid=md.guid,
        unzipDirectory=unzipped,
        modelIdentifier=md.coSimulation.modelIdentifier,
        instanceName="bench",
    )
    slave.instantiate()
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    h, t, times = 1e-3, 0.0, []
    clock = time.perf_counter_ns
    for i in range(WARMUP + STEPS):
        values = list(start)
        values[0] = 1e-6 * (i % 100)
        t0 = clock()
        slave.setReal(vin, values)
        slave.doStep(t, h)
        slave.getReal(outputs)
        t1 = clock()
        t += h
        if i >= WARMUP:
            times.append((t1 - t0) * 1e-3)
    slave.terminate()
    slave.freeInstance()
    shutil.rmtree(unzipped, ignore_errors=True)
    q = statistics.quantiles(times, n=10)
    name = md.coSimulation.modelIdentifier
    median = statistics.median(times)
    print(
        f"{name:>20}: {len(vin)} inputs, {len(outputs)} outputs: median {median:6.2f} µs"
        f"  (10 %: {q[0]:.2f}, 90 %: {q[-1]:.2f}; {STEPS} round trips)"
    )
    return median


if __name__ == "__main__":
    print("fmpy round trip: setReal(inputs) + doStep(h = 1 ms) + getReal(outputs); the last "
          "FMU is the floor the others are divided by")
    medians = [measure(f) for f in sys.argv[1:]]
    for f, m in zip(sys.argv[1:-1], medians):
        print(f"{pathlib.Path(f).stem:>20}: {m / medians[-1]:.2f} x the floor")
