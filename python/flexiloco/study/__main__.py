"""`python -m flexiloco.study FMU`: the twelve cases of the 300 m curve study, then the same
cases with the other Polach treatment of spin, the spring/pad stiffness over the spring loads
(with `--system` and `--suspension`), and the outputs of the report module."""

import argparse
import pathlib
import sys
import time

from flexiloco import report, spring_loads, study
from flexiloco.options import pair


def main(argv=None):
    p = argparse.ArgumentParser(prog="python -m flexiloco.study",
                                description=study.__doc__.splitlines()[0])
    p.add_argument("fmu")
    p.add_argument("--out", default="target/study")
    p.add_argument("--cant", type=float, default=study.CANT, help="cant D [m] (default 0.150)")
    p.add_argument("--jobs", type=int, default=None)
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                   help="a Real parameter of the FMU for every case, e.g. "
                   "solver.relTolerance=1e-6 (repeatable)")
    p.add_argument("--system", help="FlexiLocoOnTrack.ssp: the rough straight whose spring "
                   "loads the stiffness section covers (needs --suspension)")
    p.add_argument("--suspension", help="SecondarySuspension.fmu: eq. (3) over the loads "
                   "(needs --system)")
    a = p.parse_args(argv)
    if (a.system is None) != (a.suspension is None):
        p.error("--system and --suspension go together")
    overrides = dict(pair(p, "--set", item) for item in a.set)
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    results = study.run_study(a.fmu, a.cant, a.jobs, overrides=overrides or None)
    wall = time.perf_counter() - t0
    default, other, index = report.creep_law_comparison(a.fmu)
    print(f"the same cases with contact.creepLaw = {other} (default {default}):")
    compared = study.run_study(a.fmu, a.cant, a.jobs,
                               overrides={**overrides, "contact.creepLaw": index})
    stiffness = None
    ok = [r for r in results if not r["error"]]
    if a.system is not None and ok:
        curve = (1e3 * min(r["Fz_min_kN"] for r in ok), 1e3 * max(r["Fz_max_kN"] for r in ok))
        stiffness = spring_loads.section(a.fmu, a.suspension, a.system, curve)
    report.write(results, out, cant=a.cant, wall=wall, fmu=a.fmu, compared=(other, compared),
                 stiffness=stiffness, overrides=overrides)
    failed = [r for r in results + compared if r["error"]]
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
