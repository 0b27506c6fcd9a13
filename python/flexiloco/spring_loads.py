"""The spring/pad assembly's lateral stiffness (eq. 3, the pad at zero tilt) over the
vertical loads the vehicle's springs carry: on the rough straight of the SSP system's default
experiment (FlexiLoco alone with the system's irregularity inside) and in the 300 m curve.

Eq. (3) falls with the vertical load F_z (the coil approaches buckling) and, on a tilting
pad, reaches zero at a load F_0: above it the assembly pushes away from the centre. A default
is plausible only when F_0 lies above every load the runs reach.

The stiffness comes from the SecondarySuspension FMU (`spring[1].k` at zero deformation) with
FlexiLoco's own spring and pad parameters, the loads from FlexiLoco's
`bogie[b].spring[k].Fz`."""

import shutil
import tempfile

import numpy as np
from fmpy import extract, read_model_description

from flexiloco import inside
from flexiloco.slave import Slave

STEP = 0.01  # s, the system's default communication step
# F_0 is looked for up to this factor on the highest load reached (well below the default
# spring's sway-buckling load, beyond which eq. (3) does not apply and the FMU refuses).
SEARCH = 1.5
SPRINGS = [f"bogie[{b}].spring[{k}].Fz" for b in (1, 2) for k in (1, 2, 3, 4)]
# FlexiLoco's parameters that define one assembly in the SecondarySuspension FMU.
ASSEMBLY = ("spring.E", "spring.G", "spring.d", "spring.D", "spring.H", "spring.n",
            "pad.gamma", "pad.gamma3")


def rough_track_loads(fmu, ssp_path):
    """{spring: (min, max)} of F_z [N] over the whole default experiment of the system."""
    _, res = inside.simulate(fmu, ssp_path, STEP, SPRINGS)
    return {n: (float(np.min(x)), float(np.max(x))) for n, x in res.items()}


class Assembly:
    """One spring/pad assembly in the SecondarySuspension FMU at `suspension_fmu`, with the
    parameters `ASSEMBLY` taken from the FlexiLoco FMU at `flexiloco_fmu`."""

    def __init__(self, suspension_fmu, flexiloco_fmu, pads):
        start = {v.name: v.start for v in read_model_description(flexiloco_fmu).modelVariables}
        self._work = tempfile.mkdtemp(prefix="flexiloco-assembly-")
        self.slave = Slave(extract(suspension_fmu, self._work), "assembly")
        f = self.slave.fmu
        self.slave.set({**{n: float(start[n]) for n in ASSEMBLY}, "pad.enabled": pads})
        f.setupExperiment(startTime=0.0)
        f.enterInitializationMode()
        f.exitInitializationMode()

    def stiffness(self, fz):
        """Eq. (3) at the vertical load `fz` [N], zero deformation [N/m]."""
        self.slave.set({"spring[1].Fz": float(fz)})
        return self.slave.fmu.getReal([self.slave.vr["spring[1].k"]])[0]

    def zero_load(self, low, high, tol=1.0):
        """The load F_0 [N] in [low, high] where the stiffness changes sign (bisection to
        `tol` N), or None where it has one sign over the interval."""
        k_low = self.stiffness(low)
        if (k_low > 0) == (self.stiffness(high) > 0):
            return None
        while high - low > tol:
            mid = 0.5 * (low + high)
            if (self.stiffness(mid) > 0) == (k_low > 0):
                low = mid
            else:
                high = mid
        return 0.5 * (low + high)

    def close(self):
        self.slave.close()
        shutil.rmtree(self._work, ignore_errors=True)


def section(flexiloco_fmu, suspension_fmu, ssp_path, curve_loads):
    """Markdown lines of the report section; `curve_loads` = (min, max) F_z [N] of the 300 m
    curve's quasi-static spring loads over all cases."""
    rough = rough_track_loads(flexiloco_fmu, ssp_path)
    lo = min(a for a, _ in rough.values())
    hi = max(b for _, b in rough.values())
    top = max(hi, curve_loads[1])
    loads = np.arange(np.floor(min(lo, curve_loads[0]) / 5e3) * 5e3, top + 5e3, 5e3)
    pads, fixed = (Assembly(suspension_fmu, flexiloco_fmu, p) for p in (True, False))
    try:
        f0 = pads.zero_load(1e3, SEARCH * top)
        rows = [(fz, pads.stiffness(fz), fixed.stiffness(fz))
                for fz in sorted({*loads, lo, hi, *curve_loads})]
    finally:
        pads.close()
        fixed.close()
    out = ["", "## Lateral stiffness of the spring/pad assembly over the spring loads", "",
           "Eq. (3) with the pad at zero tilt (its angular stiffness `pad.gamma`) and with fixed "
           "ends, from the SecondarySuspension FMU with FlexiLoco's spring and pad parameters. "
           "Loads: F_z of the eight springs on the rough straight of the coupled system's "
           "default experiment (FlexiLoco alone with the same irregularity inside, pads on, "
           f"{STEP * 1e3:g} ms samples, whole run) and the quasi-static F_z of the 300 m curve's "
           "springs (all cases).", "",
           f"- rough straight: {lo / 1e3:.1f} … {hi / 1e3:.1f} kN",
           f"- 300 m curve (quasi-static): {curve_loads[0] / 1e3:.1f} … "
           f"{curve_loads[1] / 1e3:.1f} kN"]
    if f0 is None:
        out.append(f"- the stiffness on pads has one sign up to {SEARCH:g}× the highest load")
    else:
        margin = f0 - top
        out.append(f"- the stiffness on pads is zero at F_0 = {f0 / 1e3:.1f} kN, "
                   f"{margin / 1e3:+.1f} kN ({100 * margin / top:+.1f} %) from the highest load "
                   f"reached: {'above' if margin > 0 else 'INSIDE'} the range")
    out += ["", "| F_z kN | k on pads kN/m | k fixed ends kN/m | where |", "|---|---|---|---|"]
    for fz, kp, kf in rows:
        where = []
        if fz in (lo, hi):
            where.append("rough straight " + ("min" if fz == lo else "max"))
        if fz in curve_loads:
            where.append("curve " + ("min" if fz == curve_loads[0] else "max"))
        out.append(f"| {fz / 1e3:.1f} | {kp / 1e3:.1f} | {kf / 1e3:.1f} | {', '.join(where)} |")
    return out
