"""TrackIrregularity and TractionDrive through fmpy, and FlexiLoco's wheelset spin output
that TractionDrive reads: validation, names shared with FlexiLoco, values by hand."""

import math
import os

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.validation import validate_fmu

from conftest import Slave, fmu_path

AXLES = [5.6, 3.1, -3.1, -5.6]  # default vehicle: ±(8.7 ± 2.5)/2 m from the body centre
RAILS = [f"rail[{i},{j}].{q}" for q in ("dy", "dz") for i in range(1, 5) for j in (1, 2)]


@pytest.fixture(scope="module")
def track_fmu():
    return fmu_path("TrackIrregularity")


@pytest.fixture(scope="module")
def drive_fmu():
    return fmu_path("TractionDrive")


def names(fmu, causality):
    md = read_model_description(fmu)
    return {v.name for v in md.modelVariables if v.causality == causality}


def test_validate_and_connect_name_to_name(track_fmu, drive_fmu):
    assert validate_fmu(track_fmu) == []
    assert validate_fmu(drive_fmu) == []
    loco = fmu_path("FlexiLoco")
    loco_in, loco_out = names(loco, "input"), names(loco, "output")
    windows = {n for n in names(track_fmu, "output") if n.startswith("railWindow[")}
    assert set(RAILS) | windows == names(track_fmu, "output") and set(RAILS) <= loco_in
    assert len(windows) == 4 * (1 + 4 * 24) and windows <= loco_in
    assert "s" in loco_out and names(track_fmu, "input") == {"s"}
    torques = {f"wheelset[{i}].torque" for i in range(1, 5)}
    omegas = {f"wheelset[{i}].omega" for i in range(1, 5)}
    assert torques <= names(drive_fmu, "output") and torques <= loco_in
    assert omegas <= loco_out and names(drive_fmu, "input") == omegas | {"v", "demand"}


def rails(slave, s):
    slave.fmu.setReal([slave.vr["s"]], [s])
    return dict(zip(RAILS, slave.fmu.getReal([slave.vr[n] for n in RAILS])))


def test_wheels_see_one_track_at_their_axle_positions(track_fmu):
    t = Slave(track_fmu)
    try:
        t.start()
        # Wheelset i at s sees what wheelset 1 saw when the body was 5.6 - x_i further back.
        at = {s: rails(t, s) for s in (100.0, 97.5, 91.3, 88.8)}
        for i, x in enumerate(AXLES[1:], start=2):
            back = at[round(100.0 + x - AXLES[0], 9)]
            for q in ("dy", "dz"):
                for j in (1, 2):
                    assert at[100.0][f"rail[{i},{j}].{q}"] == pytest.approx(back[f"rail[1,{j}].{q}"], abs=1e-12)
        assert 1e-5 < max(abs(v) for v in at[100.0].values()) < 0.03
    finally:
        t.close()


def test_measured_file_source_and_its_range(track_fmu):
    t = Slave(track_fmu)
    try:
        t.fmu.setupExperiment(startTime=0.0)
        t.fmu.enterInitializationMode()
        t.fmu.setInteger([t.vr["source"]], [2])
        t.fmu.setString([t.vr["file"]], ["irregularity_example.csv"])
        t.fmu.setReal([t.vr["fadeIn.length"]], [0.0])  # the file's own values, no run-in
        t.fmu.exitInitializationMode()  # at the start value s = 80 m
        # The example file is the default synthesis at the wheel's own s: wheelset 1 at body
        # s = 94.4 m is at 100 m, a point of the file.
        got = rails(t, 100.0 - AXLES[0])
        example = os.path.join(t.dir, "resources", "irregularity_example.csv")
        row = np.loadtxt(example, delimiter=",", skiprows=1)[200]
        assert row[0] == 100.0
        assert got["rail[1,1].dy"] == pytest.approx(row[1], abs=1e-9)
        assert got["rail[1,2].dz"] == pytest.approx(row[4], abs=1e-9)
        # Wheelset 4 at 2 m behind the start of the file: an error naming file and range.
        with pytest.raises(Exception):
            rails(t, 3.6)
        assert any("is outside" in m and "irregularity_example.csv" in m for m in t.errors()), t.errors()
    finally:
        t.close()


def drive_outputs(d, v, omega, demand):
    d.fmu.setReal([d.vr["v"], d.vr["demand"]], [v, demand])
    d.fmu.setReal([d.vr[f"wheelset[{i}].omega"] for i in range(1, 5)], omega)
    return d.fmu.getReal([d.vr[f"wheelset[{i}].torque"] for i in range(1, 5)] + [d.vr["tractiveEffort"]])


def test_traction_by_hand_slip_cut_state_and_bad_demand(drive_fmu):
    d = Slave(drive_fmu)
    try:
        d.start()
        r = 0.625
        # 120 km/h without slip: 6.4 MW / 33.33 m/s = 192 kN, 30 kN.m per wheelset.
        v = 120 / 3.6
        out = drive_outputs(d, v, [v / r] * 4, 1.0)
        assert out[:4] == pytest.approx([30e3] * 4, rel=1e-12)
        assert out[4] == pytest.approx(192e3, rel=1e-12)
        # Wheelset 2 slips 8 %: 0.1 s = 2 cut time constants leave e^-2 of its torque.
        omega = [v / r, 1.08 * v / r, v / r, v / r]
        drive_outputs(d, v, omega, 1.0)
        state = d.fmu.getFMUstate()
        for k in range(10):
            d.fmu.doStep(0.01 * k, 0.01)
        t2 = d.fmu.getReal([d.vr["wheelset[2].torque"]])[0]
        assert t2 == pytest.approx(1.6e6 / (1.08 * v / r) * math.exp(-2.0), rel=1e-9)
        # Back to the saved state: full torque again.
        d.fmu.setFMUstate(state)
        assert d.fmu.getReal([d.vr["wheelset[2].torque"]])[0] == pytest.approx(1.6e6 / (1.08 * v / r), rel=1e-12)
        with pytest.raises(Exception):
            d.fmu.setReal([d.vr["demand"]], [1.5])
        assert any('"demand": 1.5 is above max = 1' in m for m in d.errors()), d.errors()
    finally:
        d.close()


def test_flexiloco_reports_the_spin_of_rolling_wheelsets():
    s = Slave(fmu_path("FlexiLoco"))
    try:
        s.start()
        s.fmu.doStep(0.0, 0.05)
        v = s.fmu.getReal([s.vr["v"]])[0]
        omega = s.fmu.getReal([s.vr[f"wheelset[{i}].omega"] for i in range(1, 5)])
        # Coasting on straight track: rolling on the 0.625 m wheels, to the creep of rolling
        # resistance (well under 0.1 %) and the centred contact's rolling radius.
        assert omega == pytest.approx([v / 0.625] * 4, rel=1e-3)
    finally:
        s.close()


def test_run_in_starts_every_wheel_on_the_designed_track(track_fmu):
    """fadeIn.length (default 50 m) from wheelset 1's position at initialization: at the
    start all eight rails are exactly where the designed track has them; 50 m further on the
    irregularity has its full size."""
    t = Slave(track_fmu)
    try:
        t.fmu.setupExperiment(startTime=0.0)
        t.fmu.enterInitializationMode()
        t.fmu.exitInitializationMode()  # s = 80 m
        start = rails(t, 80.0)
        assert all(v == 0.0 for v in start.values())
        later = rails(t, 80.0 + 60.0)
        assert max(abs(v) for v in later.values()) > 1e-4
    finally:
        t.close()
