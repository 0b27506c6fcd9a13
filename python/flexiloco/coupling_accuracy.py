"""How closely the coupled system FlexiLocoOnTrack follows its track: the wheel forces of
the SSP system against FlexiLoco with the same irregularity inside, over the communication
step, for both couplings (rail windows, rails under the wheels) and both masters.

    python -m flexiloco.coupling_accuracy WINDOWS.ssp POINTS.ssp FLEXILOCO.fmu [--out DIR]

The case is the archives' default experiment (straight track, ERRI B176 high level, seed 1,
120 km/h, coasting) up to 8 s. The reference is FlexiLoco alone with `irregularity.source =
synthetic` and TrackIrregularity's seed, scale and run-in: the same rails, evaluated at
every wheel's own position at every evaluation. The measure, for Y and Q of all eight
wheels, low-passed at 20 Hz (EN 14363), from 2 s to 8 s: the RMS of the difference over the
RMS of the reference's variation about its mean, pooled over the wheels. Each system is
also compared with itself at 0.2 ms (libcosim), at the steps that are multiples of it.

Writes `accuracy.md` and `accuracy.csv` into DIR (default target/cosim).
"""

import argparse
import csv
import multiprocessing
import pathlib
from concurrent.futures import ProcessPoolExecutor

import numpy as np

from flexiloco import cosim, inside, quasistatic, ssp

STEPS = (0.0005, 0.001, 0.002, 0.005, 0.01)  # s
FINE = 0.0002  # s, the systems' own reference step
MASTERS = ("libcosim", "fmpy-gauss-seidel")
STOP = 8.0  # s
EVALUATE = (2.0, 8.0)  # s
FORCES = [f"wheel[{i},{j}].{q}" for i, j in cosim.WHEELS for q in ("Y", "Q")]


def reference(fmu, ssp_path, step, stop=STOP):
    """(t, {force: array}) of FlexiLoco alone with the irregularity inside, at `step` up to
    `stop`, for t_1 … t_n (as `cosim.simulate` returns them)."""
    return inside.simulate(fmu, ssp_path, step, FORCES, stop)


def coupled(path, master, step, stop=STOP):
    """(t, {force: array}) of the SSP system at `path` up to `stop`."""
    t, res = cosim.simulate(path, master, stop, step, {}, [f"loco.{n}" for n in FORCES])
    return t, {n: res[f"loco.{n}"] for n in FORCES}


def deviation(t, got, want, quantity):
    """RMS difference over RMS variation of the 20 Hz low-passed forces `quantity` (Y or Q)
    of all wheels, from EVALUATE[0] to EVALUATE[1]."""
    dt = float(np.median(np.diff(t)))
    window = (t >= EVALUATE[0]) & (t <= EVALUATE[1])
    err, var = 0.0, 0.0
    for n in FORCES:
        if not n.endswith("." + quantity):
            continue
        a = quasistatic.lowpass(got[n], dt)[window]
        b = quasistatic.lowpass(want[n], dt)[window]
        err += float(np.sum((a - b) ** 2))
        var += float(np.sum((b - np.mean(b)) ** 2))
    return (err / var) ** 0.5


def _job(kind, *args):
    try:
        return (reference if kind == "reference" else coupled)(*args), None
    except ssp.SspError as e:
        return None, str(e)


def measure(window_ssp, points_ssp, fmu, progress=print, workers=2):
    """{(coupling, master, step): (Y, Q) against the reference, and against the same system
    at FINE} and the runs' errors."""
    systems = {"windows": window_ssp, "points": points_ssp}
    jobs = {("reference", h): ("reference", fmu, window_ssp, h) for h in STEPS}
    for c, path in systems.items():
        jobs[(c, "libcosim", FINE)] = ("coupled", path, "libcosim", FINE)
        for m in MASTERS:
            for h in STEPS:
                jobs[(c, m, h)] = ("coupled", path, m, h)
    ctx = multiprocessing.get_context("spawn")
    results, errors = {}, {}
    with ProcessPoolExecutor(workers, mp_context=ctx) as pool:
        futures = {key: pool.submit(_job, *job) for key, job in jobs.items()}
        for key, fut in futures.items():
            res, err = fut.result()
            if err:
                errors[key] = err
                progress(f"{key}: FAILED: {err}")
            else:
                results[key] = res
                progress(f"{key}: done")
    table = {}
    for c in systems:
        fine = results.get((c, "libcosim", FINE))
        for m in MASTERS:
            for h in STEPS:
                run, ref = results.get((c, m, h)), results.get(("reference", h))
                if run is None or ref is None:
                    continue
                t, got = run
                tr, want = ref
                n = min(len(t), len(tr))
                assert np.allclose(t[:n], tr[:n]), (c, m, h)
                row = [deviation(t[:n], got, want, q) for q in ("Y", "Q")]
                k = int(round(h / FINE))
                if fine is not None and abs(h / FINE - k) < 1e-9:
                    # Only where the fine run has the coarse run's points.
                    tf, wf = fine
                    # The fine run sampled at the coarse run's points.
                    assert np.allclose(tf[k - 1::k][:n], t[:n]), (c, m, h)
                    fine_at = {name: wf[name][k - 1::k][:n] for name in FORCES}
                    row += [deviation(t[:n], got, fine_at, q) for q in ("Y", "Q")]
                table[(c, m, h)] = row
    return table, errors


def write(out, table, errors):
    out = pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "accuracy.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["coupling", "master", "step_s", "Y_vs_internal", "Q_vs_internal",
                    "Y_vs_0.2ms", "Q_vs_0.2ms"])
        for (c, m, h), row in table.items():
            w.writerow([c, m, h] + [f"{x:.4g}" for x in row])
    pct = lambda x: f"{100 * x:.1f} %"
    lines = [
        "# Coupling accuracy of FlexiLocoOnTrack",
        "",
        "Straight track, ERRI B176 high level (seed 1), 120 km/h, coasting; wheel forces Y and Q "
        "of all eight wheels, 20 Hz low-pass, 2–8 s: RMS difference over RMS variation. "
        "*internal*: against FlexiLoco with the same irregularity inside "
        "(`irregularity.source = synthetic`); *0.2 ms*: against the same system at a 0.2 ms "
        "communication step in libcosim (– where the step is not a multiple of 0.2 ms).",
        "",
        "| coupling | master | step | Y (internal) | Q (internal) | Y (0.2 ms) | Q (0.2 ms) |",
        "|---|---|---|---|---|---|---|",
    ]
    for (c, m, h), row in table.items():
        cells = [pct(x) for x in row] + ["–"] * (4 - len(row))
        lines.append(f"| {c} | {m} | {h * 1e3:g} ms | " + " | ".join(cells) + " |")
    for key, err in errors.items():
        lines.append(f"\nFailed: {key}: {err}")
    text = "\n".join(lines) + "\n"
    (out / "accuracy.md").write_text(text)
    return text


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("windows", help="FlexiLocoOnTrack.ssp (rail windows)")
    p.add_argument("points", help="FlexiLocoOnTrackPoints.ssp (rails under the wheels)")
    p.add_argument("fmu", help="FlexiLoco.fmu")
    p.add_argument("--out", default="target/cosim")
    a = p.parse_args(argv)
    table, errors = measure(a.windows, a.points, a.fmu)
    print(write(a.out, table, errors))
    print(f"wrote {pathlib.Path(a.out) / 'accuracy.md'}")
    return 1 if errors else 0


if __name__ == "__main__":
    raise SystemExit(main())
