"""Real-time factor of FlexiLocoOnTrack in libcosim on one core, beside libcosim's own cost.

Usage: python cosim_bench.py FlexiLocoOnTrack.ssp FlexiLoco.fmu LinearOscillator.fmu

The process is pinned to one CPU. Each run simulates STOP seconds of the archive's default
experiment (straight track, 120 km/h, high-level irregularities, coasting) with no observer
attached, at communication steps of 10 ms and 1 ms; the initialization and first step are
timed apart from the rest:

* the coupled system (TrackIrregularity + FlexiLoco + TractionDrive) from the .ssp, each
  measurement in a child process (libcosim ends its process on a model error during
  initialization); should the default experiment fail, it is measured on the designed
  track (irregularity scale 0) and the output says so;
* FlexiLoco alone in libcosim with the same parameters (what the coupling adds is the
  difference);
* LinearOscillator alone at 1 ms: its wall time per step is libcosim's per-step overhead for
  one FMU (set inputs, doStep, get outputs through FMI Library, algorithm bookkeeping);
* TrackIrregularity and TractionDrive alone at 10 ms with the archive's values: what the
  coupled system spends outside FlexiLoco, and so what 50x real time leaves for FlexiLoco;
* FlexiLoco's evaluations and accepted steps per simulated second in the coupled system at
  10 ms (its outputs solver.evaluations and solver.steps, from a run with an observer that
  is not timed);
* FlexiLoco alone on its own default experiment (the curve entry, 20 s) at 10 ms in
  libcosim beside the same in fmpy's simulate_fmu (reading realtime.py's five outputs), and
  each of the two importers' floor: LinearOscillator stepped the same way.
"""

import json
import os
import shutil
import tempfile
import subprocess
import sys
import time

# numpy's OpenBLAS threads spin after use and would share the one core (see realtime.py).
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

from libcosimpy.CosimExecution import CosimExecution  # noqa: E402
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimSlave import CosimLocalSlave

from fmpy import extract, simulate_fmu

import realtime  # noqa: E402  (the script beside this one: the outputs fmpy records)
from flexiloco import cosim, libcosim, ssp

STOP = 20.0


def timed(execution, step, stop=STOP):
    """(wall time of the initialization and first step, wall time of the steps after it to
    `stop`) [s] of a libcosim execution."""
    walls = []
    for stop in (step, stop):
        t0 = time.perf_counter()
        if not execution.simulate_until(round(stop * 1e9)):
            raise RuntimeError(f"libcosim stopped early: {execution.status()}")
        walls.append(time.perf_counter() - t0)
    return walls


def alone(fmu, name, step, values):
    """One FMU in a libcosim execution at `step` with Real initial values {name: value}."""
    ex = CosimExecution.from_step_size(int(step * 1e9))
    index = ex.add_local_slave(CosimLocalSlave(fmu_path=fmu, instance_name=name))
    refs = {v.name.decode(): v.reference for v in ex.slave_variables(index)}
    for k, v in values.items():
        ex.real_initial_value(index, refs[k], v)
    return ex


def main(archive, loco, oscillator):
    log_output_level(CosimLogLevel.ERROR)
    cpu = min(os.sched_getaffinity(0))
    os.sched_setaffinity(0, {cpu})
    print(f"libcosim, {STOP:.0f} s simulated on one core (CPU {cpu}), no observer")
    steps = round(STOP / 1e-3) - 1
    _, w = timed(alone(oscillator, "osc", 1e-3, {}), 1e-3)
    per_step = w / steps
    print(f"  LinearOscillator, 1 ms: {w:.2f} s for {steps} steps: libcosim overhead "
          f"{per_step * 1e6:.1f} µs per step (caps 1 ms stepping at "
          f"{1e-3 / per_step:.0f}x real time)")
    with ssp.read(archive) as system:
        reals = {name: {k: v for k, (kind, v) in c.values.items() if kind == "Real"}
                 for name, c in system.components.items()}
        loco_values = reals["loco"]
        # The other two components alone at 10 ms, with the archive's Real values: what the
        # coupled system spends outside FlexiLoco (each includes libcosim's step overhead).
        others = 0.0
        for name in ("track", "drive"):
            c = system.components[name]
            _, w = timed(alone(str(c.source), name, 1e-2, reals[name]), 1e-2)
            per = w / (round(STOP / 1e-2) - 1)
            others += per
            print(f"  {c.source.stem} alone, 10 ms: {per * 1e6:.1f} µs per step")
    print(f"  at 10 ms the two cost {others / 1e-2 * 1e3:.1f} ms per simulated second with "
          f"libcosim's overhead for them; 50x real time leaves FlexiLoco "
          f"{(1 / 50 - others / 1e-2) * 1e3:.1f} ms per simulated second")
    print("  (real-time factors after the initialization and first step, timed apart)")
    for step in (1e-2, 1e-3):
        _, w_floor = timed(alone(oscillator, "osc", step, {}), step)
        init_alone, w_alone = timed(alone(loco, "loco", step, loco_values), step)
        walls, case = None, "default experiment"
        for overrides in ({}, {"track.scale": 0.0}):
            walls = coupled(archive, step, overrides, cpu)
            if walls is not None:
                break
            case = "designed track (track.scale = 0): the default experiment failed"
        if walls is None:
            print(f"  {step * 1e3:.0f} ms: the coupled system fails in libcosim")
            continue
        init_sys, w_sys = walls
        sim = STOP - step
        print(f"  {step * 1e3:.0f} ms: coupled system ({case}) {w_sys:.2f} s wall, "
              f"{sim / w_sys:.1f}x real time, initialization {init_sys:.2f} s; FlexiLoco "
              f"alone {w_alone:.2f} s, {sim / w_alone:.1f}x, initialization {init_alone:.2f} s;"
              f" the coupling costs {(w_sys - w_alone) / (sim / step) * 1e6:.1f} µs per step")
        print(f"        floor (LinearOscillator alone, same step) {w_floor:.3f} s, "
              f"{sim / w_floor:.0f}x: coupled system / floor = {w_sys / w_floor:.1f}, "
              f"FlexiLoco alone / floor = {w_alone / w_floor:.1f}")
    work(archive)
    own_default_experiment(loco, oscillator)
    print(f"  the curve runs of `cargo xtask cosim` ({cosim.CURVE_STOP:.1f} s simulated):")
    for name, step, demand in [("coasting", 1e-2, 0.0), ("full demand", 1e-2, 1.0),
                               ("full demand", 1e-3, 1.0)]:
        overrides = {**cosim.CURVE, "track.scale": 0.0, "drive.demand": demand}
        walls = coupled(archive, step, overrides, cpu, cosim.CURVE_STOP)
        if walls is None:
            print(f"    {name}, {step * 1e3:g} ms: fails in libcosim")
            continue
        print(f"    {name}, {step * 1e3:g} ms: {walls[1]:.2f} s wall, "
              f"{(cosim.CURVE_STOP - step) / walls[1]:.1f}x real time")


def work(archive, step=1e-2):
    """Prints FlexiLoco's integration work per simulated second in the coupled system's
    default experiment at `step` [s]: its outputs solver.evaluations and solver.steps at the
    end of a run with an observer (not timed)."""
    names = ["loco.solver.evaluations", "loco.solver.steps"]
    try:
        t, rec = libcosim.Execution(archive, step).record(STOP, names)
    except Exception as e:  # a failed run has no counts; the timing above says why
        print(f"  FlexiLoco's work in the coupled system: not measured ({e})")
        return
    evaluations, steps = (rec[n][-1] / t[-1] for n in names)
    print(f"  FlexiLoco in the coupled system, {step * 1e3:.0f} ms: {evaluations:.0f} "
          f"evaluations and {steps:.0f} accepted steps per simulated second")


def own_default_experiment(loco, oscillator, step=1e-2):
    """FlexiLoco's own default experiment in libcosim and in fmpy, each beside its floor."""
    print(f"  FlexiLoco alone, its own default experiment (curve entry), {step * 1e3:g} ms:")
    sim = STOP - step
    walls = {}
    for name, fmu in (("FlexiLoco", loco), ("LinearOscillator", oscillator)):
        _, walls[("libcosim", name)] = timed(alone(fmu, "x", step, {}), step)
        work = extract(fmu, tempfile.mkdtemp())
        try:
            output = realtime.OUTPUTS if name == "FlexiLoco" else ["x"]
            t0 = time.perf_counter()
            simulate_fmu(work, stop_time=STOP, step_size=step, output_interval=step,
                         output=output, validate=False)
            walls[("fmpy", name)] = time.perf_counter() - t0
        finally:
            shutil.rmtree(work, ignore_errors=True)
    for importer in ("libcosim", "fmpy"):
        w, floor = walls[(importer, "FlexiLoco")], walls[(importer, "LinearOscillator")]
        print(f"    {importer}: {w:.3f} s wall, {sim / w:.1f}x real time; floor {floor:.3f} s; "
              f"FlexiLoco / floor = {w / floor:.2f}")
    ratio = walls[("libcosim", "FlexiLoco")] / walls[("fmpy", "FlexiLoco")]
    print(f"    libcosim / fmpy = {ratio:.2f} (fmpy's time includes reading the model "
          "description and instantiating)")


def coupled(archive, step, overrides, cpu, stop=STOP):
    """`timed` of the archive in libcosim in a child process on `cpu`, or None when it
    fails."""
    code = ("import json, os, sys; sys.path.insert(0, sys.argv[5]); import cosim_bench as b; "
            "from flexiloco import libcosim; os.sched_setaffinity(0, {int(sys.argv[4])}); "
            "ex = libcosim.Execution(sys.argv[1], float(sys.argv[2]), json.loads(sys.argv[3])); "
            "print(*b.timed(ex.execution, float(sys.argv[2]), float(sys.argv[6])))")
    here = os.path.dirname(os.path.abspath(__file__))
    run = subprocess.run([sys.executable, "-c", code, archive, str(step), json.dumps(overrides),
                          str(cpu), here, str(stop)], capture_output=True, text=True)
    try:
        return [float(x) for x in run.stdout.strip().splitlines()[-1].split()]
    except (ValueError, IndexError):
        return None


if __name__ == "__main__":
    main(*sys.argv[1:4])
