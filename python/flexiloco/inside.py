"""FlexiLoco alone on the track of the SSP system FlexiLocoOnTrack: the system's FlexiLoco
parameters, and its TrackIrregularity (seed, scale) as FlexiLoco's own irregularity
(`irregularity.source = synthetic`). The rails are then the ones the coupled system's track
model gives, evaluated at every wheel's own position at every evaluation."""

import shutil
import tempfile

import numpy as np
from fmpy import extract

from flexiloco import ssp
from flexiloco.slave import Slave


def simulate(fmu, ssp_path, step, outputs, stop=None):
    """(t, {output: array}) of the FlexiLoco FMU at `fmu` on the system's track at the
    communication step `step` [s] from the system's start to `stop` (default: the system's
    stop), at t_1 … t_n as libcosim counts them."""
    with ssp.read(ssp_path) as system:
        loco = {k: v for k, (_, v) in system.components["loco"].values.items()}
        track = {k: v for k, (_, v) in system.components["track"].values.items()}
        times = ssp.time_points(system.start, system.stop if stop is None else stop, step)
    loco.pop("rails.window", None)
    work = tempfile.mkdtemp(prefix="flexiloco-inside-")
    s = Slave(extract(fmu, work), "inside")
    try:
        f = s.fmu
        s.set({**{k: v for k, v in loco.items() if k != "v"},
               "irregularity.source": 2,
               "irregularity.seed": int(track.get("seed", 1)),
               "irregularity.scale": float(track.get("scale", 1.0))})
        f.setupExperiment(startTime=times[0])
        f.enterInitializationMode()
        s.set({"v": loco["v"]})
        f.exitInitializationMode()
        refs = [s.vr[n] for n in outputs]
        rows = []
        for t0, t1 in zip(times[:-1], times[1:]):
            f.doStep(t0, t1 - t0)
            rows.append(f.getReal(refs))
    finally:
        s.close()
        shutil.rmtree(work, ignore_errors=True)
    data = np.array(rows)
    return np.array(times[1:]), {n: data[:, k] for k, n in enumerate(outputs)}
