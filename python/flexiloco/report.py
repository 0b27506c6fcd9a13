"""Outputs of the curve study: terminal table, curve300.csv, report.md."""

import csv

from fmpy import read_model_description

from flexiloco import study
from flexiloco.study import COLUMNS, WHEELS

# The paper's published observations (§4) and the tolerances the study accepts, kN.
PAPER = [
    ("Y12(nopads) − Y12(pads), I = 0", 3.3, 1.0,
     lambda c: c["nopads", 0]["Y12"] - c["pads", 0]["Y12"]),
    ("Y12(nopads) − Y12(pads), I = 165 mm", 0.3, 1.0,
     lambda c: c["nopads", 165]["Y12"] - c["pads", 165]["Y12"]),
    ("Y12 − Y32 without pads, I = 0", 6.5, 1.0,
     lambda c: c["nopads", 0]["Y12"] - c["nopads", 0]["Y32"]),
    ("Y12 − Y32 without pads, I = 165 mm", 13.3, 1.5,
     lambda c: c["nopads", 165]["Y12"] - c["nopads", 165]["Y32"]),
    ("Y12 − Y32 with pads, I = 0", 2.3, 1.0,
     lambda c: c["pads", 0]["Y12"] - c["pads", 0]["Y32"]),
    ("Y12 − Y32 with pads, I = 165 mm", 11.1, 1.5,
     lambda c: c["pads", 165]["Y12"] - c["pads", 165]["Y32"]),
]


def by_case(results):
    return {(r["variant"], r["I_mm"]): r for r in results if not r["error"]}


def gamma_front(c, variant, i_mm):
    return c[variant, i_mm]["gamma1"]


def observations(results):
    """(text, paper, tolerance, ours or None, inside) for each published number, then the
    two γ trends."""
    c = by_case(results)
    rows = []
    for text, paper, tol, f in PAPER:
        try:
            ours = f(c)
        except KeyError:
            ours = None
        rows.append((text, paper, tol, ours, ours is not None and abs(ours - paper) <= tol))
    try:
        ratio = gamma_front(c, "pads", 165) / gamma_front(c, "pads", 0)
        g = [gamma_front(c, "nopads", i) for i in (0, 33, 66, 99, 132, 165)]
        spread = max(abs(x / g[0] - 1.0) for x in g)
    except (KeyError, ZeroDivisionError):
        ratio = spread = None
    rows.append(("γ1 with pads, I = 165 mm / I = 0 (≥ 1.5)", 1.5, None, ratio,
                 ratio is not None and ratio >= 1.5))
    rows.append(("γ1 without pads, largest deviation from I = 0 (≤ 20 %)", 0.2, None, spread,
                 spread is not None and spread <= 0.2))
    return rows


def fmt(x, digits=1):
    return "—" if x is None else f"{x:.{digits}f}"


def table(results):
    head = f"{'variant':>7} {'I':>4} {'v':>6} " + " ".join(f"{'Y' + str(i) + str(j):>6}" for i, j in WHEELS)
    head += f" {'γ1':>6} {'γ2':>6} {'β1':>6} {'β2':>6} {'ΣY':>6} {'ΣYexp':>6} {'RTF':>5}"
    lines = [head, f"{'':>7} {'mm':>4} {'km/h':>6} " + "  (kN; γ kN·m/rad; β mrad)"]
    for r in results:
        if r["error"]:
            lines.append(f"{r['variant']:>7} {r['I_mm']:4d} {r['v_kmh']:6.1f} FAILED: {r['error']}")
            continue
        row = f"{r['variant']:>7} {r['I_mm']:4d} {r['v_kmh']:6.1f} "
        row += " ".join(f"{r[f'Y{i}{j}']:6.1f}" for i, j in WHEELS)
        row += f" {r['gamma1']:6.0f} {r['gamma2']:6.0f} {r['beta1']:6.2f} {r['beta2']:6.2f}"
        row += f" {r['sumY_kN']:6.1f} {r['sumY_expected_kN']:6.1f} {r['sim_s'] / r['wall_s']:5.2f}"
        lines.append(row)
    return "\n".join(lines)


def write_csv(results, path):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(COLUMNS)
        for r in results:
            if r["error"]:
                continue
            w.writerow([r["variant"], r["I_mm"], f"{r['v_kmh']:.3f}"]
                       + [f"{r[k]:.4f}" for k in COLUMNS[3:]])


# The defaults calibrated against the paper's observations, and why (see the vehicle and
# spring/pad documentation for the sources of every other value).
CALIBRATED = [
    ("pad.gamma", 1e-3, "kN·m/rad",
     "angular stiffness of the tilting pad at zero tilt: it sets the I = 0 numbers with pads "
     "(lower: larger Y12(no pads) − Y12(pads), smaller Y12 − Y32 with pads); a soft rubber "
     "tilting pad of some tens of kN·m/rad"),
    ("pad.gamma3", 1e-3, "kN·m/rad³",
     "cubic term, kept at γ_p/(3·0.05²): the pad's tangent stiffness doubles at 50 mrad tilt"),
    ("lateralStop.pairStiffness", 1e-6, "MN/m",
     "initial stiffness of the pair of progressive rubber lateral stops at ±0.8 m from the "
     "pivot (tripled 20 mm in): it sets the I = 165 mm numbers (stiffer: more yaw restraint "
     "once the body presses on the stops, larger Y12 − Y32)"),
    ("lateralStop.clearance", 1e3, "mm", "free lateral play before the stops (not tuned)"),
]


def calibration(fmu):
    md = read_model_description(fmu)
    start = {v.name: v.start for v in md.modelVariables}
    out = ["", "## Calibrated defaults", "",
           "| parameter | value | why |", "|---|---|---|"]
    for name, scale, unit, why in CALIBRATED:
        out.append(f"| `{name}` | {float(start[name]) * scale:g} {unit} | {why} |")
    return out


# The creep law each law's Y_qst is shown beside (the two ways of Polach's method to treat spin).
COMPARED_LAW = {"polach": "polachAddedSpin", "polachAddedSpin": "polach"}


def creep_law_comparison(fmu):
    """(default law, compared law, the compared law's enumeration value) of
    `contact.creepLaw`."""
    md = read_model_description(fmu)
    var = next(v for v in md.modelVariables if v.name == "contact.creepLaw")
    names = [item.name for item in var.declaredType.items]
    default = names[int(var.start) - 1]
    other = COMPARED_LAW.get(default, "polach")
    return default, other, names.index(other) + 1


def law_comparison(results, compared, fmu):
    """Y_qst per wheel with the default creep law beside `compared` = (law, results)."""
    default, _, _ = creep_law_comparison(fmu)
    other, second = compared
    c = by_case(second)
    out = ["", f"## Y_qst per wheel: creep law {default} (default) and {other}", "",
           "Each cell: default law / the other law / difference (kN).", "",
           "| variant | I mm | " + " | ".join(f"Y{i}{j}" for i, j in WHEELS) + " |",
           "|" + "---|" * 10]
    for r in results:
        o = c.get((r["variant"], r["I_mm"]))
        if r["error"] or o is None:
            continue
        out.append(f"| {r['variant']} | {r['I_mm']} | " + " | ".join(
            f"{r[f'Y{i}{j}']:.1f} / {o[f'Y{i}{j}']:.1f} / {r[f'Y{i}{j}'] - o[f'Y{i}{j}']:+.1f}"
            for i, j in WHEELS) + " |")
    out += ["", f"The paper's observations with {other}:", "",
            "| quantity | paper | tolerance | ours | inside |", "|---|---|---|---|---|"]
    for text, paper, tol, ours, inside in observations(second):
        t = "—" if tol is None else f"± {tol}"
        out.append(f"| {text} | {paper} | {t} | {fmt(ours, 2)} | {'yes' if inside else 'NO'} |")
    return out


def markdown(results, cant, wall, fmu, compared=None, stiffness=None, overrides=None):
    out = ["# 300 m curve: quasi-static guiding forces with and without tilting pads", ""]
    out += [
        f"R = 300 m right-hand curve, cant D = {cant * 1e3:.0f} mm (the paper gives no cant; "
        "this is an assumption, `--cant` changes it), cant deficiency I = 0 … 165 mm with the "
        "speed from I = 2s0·v²/(g·R) − D (2s0 = 1.5 m), μ = 0.40, S1002 / 60E1 1:40, track "
        "gauge 1435 mm, wheelset gauge 1425 mm; default vehicle of the FlexiLoco FMU"
        + ("" if not overrides else ", with " + ", ".join(
            f"`{k} = {v:g}`" for k, v in overrides.items()) + " in every case") + ".",
        "",
        f"Track for each case: {study.STRAIGHT:.0f} m straight, {study.TRANSITION:.0f} m clothoid "
        f"with linear cant ramp ({cant / study.TRANSITION * 1e3:.1f} mm/m), then the arc; the "
        "vehicle starts on the straight in static equilibrium. Y_qst and Q_qst are the 50 % "
        "values of the 20 Hz low-passed forces (2nd-order Butterworth, 5 ms sampling) from the "
        f"moment the rear wheelset has run {study.SETTLE:.0f} m in the arc, over "
        f"{study.EVALUATE:.0f} m; the run ends there. "
        "Y is the whole lateral rail-on-wheel force in track axes, positive towards the inside "
        "of the curve. γ is eq. (12) from the spring forces (kN·m/rad, 50 % value), β the "
        "bogie yaw relative to the body (mrad, about z up: negative turns right).",
        "",
        "## The paper's observations beside ours",
        "",
        "| quantity | paper | tolerance | ours | inside |",
        "|---|---|---|---|---|",
    ]
    for text, paper, tol, ours, inside in observations(results):
        t = "—" if tol is None else f"± {tol}"
        out.append(f"| {text} | {paper} | {t} | {fmt(ours, 2)} | {'yes' if inside else 'NO'} |")
    out += calibration(fmu)
    if compared is not None:
        out += law_comparison(results, compared, fmu)
    if stiffness is not None:
        out += stiffness
    out += ["", "## All cases (kN; γ kN·m/rad; β mrad)", "", "| " + " | ".join(
        ["variant", "I mm", "v km/h"] + [f"Y{i}{j}" for i, j in WHEELS]
        + ["γ1", "γ2", "β1", "β2"]) + " |", "|" + "---|" * 17]
    for r in results:
        if r["error"]:
            out.append(f"| {r['variant']} | {r['I_mm']} | {r['v_kmh']:.1f} | failed: "
                       f"{r['error']} |")
            continue
        cells = [r["variant"], str(r["I_mm"]), f"{r['v_kmh']:.1f}"]
        cells += [f"{r[f'Y{i}{j}']:.1f}" for i, j in WHEELS]
        cells += [f"{r['gamma1']:.0f}", f"{r['gamma2']:.0f}", f"{r['beta1']:.2f}",
                  f"{r['beta2']:.2f}"]
        out.append("| " + " | ".join(cells) + " |")
    out += ["", "Q_qst per wheel (kN):", "", "| variant | I mm | " + " | ".join(
        f"Q{i}{j}" for i, j in WHEELS) + " |", "|" + "---|" * 10]
    for r in results:
        if not r["error"]:
            out.append(f"| {r['variant']} | {r['I_mm']} | " + " | ".join(
                f"{r[f'Q{i}{j}']:.1f}" for i, j in WHEELS) + " |")
    out += [
        "", "## Quasi-static balance", "",
        "ΣY of all eight wheels against the uncompensated lateral force m·(v²/R − g·D/(2s0)) "
        "(m = total mass), and against the same balance without the small-angle step, "
        "m·(v²/R·cos φ − g·sin φ) with sin φ = D/(2s0) (the in-plane components in the rolled "
        "track plane). Settling: change of the low-passed Y12 between the first and the "
        "second half of the evaluated section.", "",
        "| variant | I mm | ΣY kN | m·(v²/R − g·D/2s0) kN | error kN | error % | "
        "m·(v²/R·cos φ − g·sin φ) kN | error kN | settling kN |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in results:
        if r["error"]:
            continue
        err = r["sumY_kN"] - r["sumY_expected_kN"]
        rel = f"{100 * err / r['sumY_expected_kN']:.2f}" if abs(r["sumY_expected_kN"]) > 1 else "—"
        exact = r["sumY_inplane_kN"]
        out.append(f"| {r['variant']} | {r['I_mm']} | {r['sumY_kN']:.2f} | "
                   f"{r['sumY_expected_kN']:.2f} | {err:.2f} | {rel} | {exact:.2f} | "
                   f"{r['sumY_kN'] - exact:.2f} | {r['settle_kN']:.2f} |")
    out += ["", "## Run time", "",
            f"Wall time of the twelve cases: {wall:.1f} s (parallel over the cores).", "",
            "| variant | I mm | simulated s | wall s | real-time factor | integration steps |",
            "|---|---|---|---|---|---|"]
    for r in results:
        if not r["error"]:
            out.append(f"| {r['variant']} | {r['I_mm']} | {r['sim_s']:.2f} | {r['wall_s']:.2f} "
                       f"| {r['sim_s'] / r['wall_s']:.2f} | {r['steps']} |")
    return "\n".join(out) + "\n"


def write(results, out, cant, wall, fmu, compared=None, stiffness=None, overrides=None):
    print()
    print(table(results))
    print()
    for text, paper, tol, ours, inside in observations(results):
        print(f"  {text}: paper {paper}, ours {fmt(ours, 2)} {'ok' if inside else 'OUTSIDE'}")
    write_csv(results, out / "curve300.csv")
    if compared is not None:
        other, second = compared
        for text, paper, tol, ours, inside in observations(second):
            print(f"  with {other}: {text}: paper {paper}, ours {fmt(ours, 2)} "
                  f"{'ok' if inside else 'OUTSIDE'}")
    text = markdown(results, cant, wall, fmu, compared, stiffness, overrides)
    (out / "report.md").write_text(text)
    print(f"\nwrote {out / 'curve300.csv'}, {out / 'report.md'} (wall {wall:.1f} s)")
