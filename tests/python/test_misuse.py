"""Misuse through fmpy: each gives fmi2Error with a logged message naming the function and
the variable, never a crash; several instances in threads stay independent. A status query
the slave cannot answer gives fmi2Discard and leaves the instance stepping on."""

import math
import threading

import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import fmi2DoStepStatus, fmi2LastSuccessfulTime, fmi2PendingStatus, fmi2Terminated

from conftest import Slave, fmu_path

FMUS = ["FlexiLoco", "SecondarySuspension", "LinearOscillator", "TrackIrregularity",
        "TractionDrive"]
KINDS = {fmi2DoStepStatus: "fmi2DoStepStatus", fmi2PendingStatus: "fmi2PendingStatus",
         fmi2LastSuccessfulTime: "fmi2LastSuccessfulTime", fmi2Terminated: "fmi2Terminated"}
# The queries a synchronous slave answers: the end of its last step, and "not terminated".
GIVEN = {("getRealStatus", fmi2LastSuccessfulTime), ("getBooleanStatus", fmi2Terminated)}
FMI2_DISCARD = 2


def refused(slave, call, *words):
    with pytest.raises(FMICallException):
        call()
    text = " ".join(slave.errors())
    for w in words:
        assert w in text, f"{w!r} not in {text!r}"


def test_wrong_call_order(slave):
    refused(slave, lambda: slave.fmu.doStep(0.0, 0.1), "fmi2DoStep", "not allowed")


def test_unknown_value_reference(slave):
    slave.start()
    refused(slave, lambda: slave.fmu.getReal([9999]), "fmi2GetReal", "9999")


def test_nan_input(slave):
    slave.start()
    yaw = slave.vr["bogie.yaw"]
    refused(slave, lambda: slave.fmu.setReal([yaw], [math.nan]), "fmi2SetReal", "bogie.yaw", "finite")


def test_out_of_range_parameter(slave):
    n = slave.vr["spring.n"]
    refused(slave, lambda: slave.fmu.setReal([n], [0.5]), "spring.n", "below min")


def test_parameter_broken_rule_at_initialization(slave):
    d = slave.vr["spring.d"]
    slave.fmu.setReal([d], [0.0])
    slave.fmu.setupExperiment(startTime=0.0)
    slave.fmu.enterInitializationMode()
    refused(slave, slave.fmu.exitInitializationMode, "fmi2ExitInitializationMode", "spring.d", "> 0")


def test_load_above_shear_stiffness(slave):
    slave.start()
    fz = slave.vr["spring[3].Fz"]
    slave.fmu.setReal([fz], [1e9])
    refused(slave, lambda: slave.fmu.doStep(0.0, 0.01), "spring[3].Fz", "shear stiffness")


def test_missing_table(slave):
    table = slave.vr["pad.table"]
    slave.fmu.setString([table], ["no_such_table.csv"])
    slave.fmu.enterInitializationMode()
    refused(slave, slave.fmu.exitInitializationMode, "pad.table", "no_such_table.csv")


def test_fixed_parameter_after_initialization(slave):
    slave.start()
    ep = slave.vr["Ep"]
    refused(slave, lambda: slave.fmu.setReal([ep], [1.2]), "Ep", "fixed parameter")


def test_wrong_step_start_and_size(slave):
    slave.start()
    refused(slave, lambda: slave.fmu.doStep(0.5, 0.1), "currentCommunicationPoint")
    slave.fmu.reset()
    slave.start()
    refused(slave, lambda: slave.fmu.doStep(0.0, 0.0), "communicationStepSize")


def test_percent_in_a_message_is_harmless(slave):
    table = slave.vr["pad.table"]
    slave.fmu.setString([table], ["%s%n%s%n.csv"])
    slave.fmu.enterInitializationMode()
    refused(slave, slave.fmu.exitInitializationMode, "%s%n%s%n.csv")


def test_shipped_table_matches_physics(slave, suspension_fmu):
    slave.start()
    out = [slave.vr[n] for n in ("bogie.gamma", "spring[1].k")]
    yaw = slave.vr["bogie.yaw"]
    slave.fmu.setReal([yaw], [0.01])
    slave.fmu.doStep(0.0, 0.01)
    physics = slave.fmu.getReal(out)
    other = Slave(suspension_fmu, "table")
    try:
        other.fmu.setString([other.vr["pad.table"]], ["pad_characteristic.csv"])
        other.start()
        other.fmu.setReal([yaw], [0.01])
        other.fmu.doStep(0.0, 0.01)
        table = other.fmu.getReal(out)
    finally:
        other.close()
    for p, t in zip(physics, table):
        assert abs(t - p) < 0.02 * abs(p), (p, t)


def test_four_threads_each_with_its_own_instance(suspension_fmu):
    results, errors = {}, []
    # fmpy changes the process's working directory while it loads an FMU's library and
    # changes it back after: threads loading at once can leave it in another's extraction
    # folder, which is deleted later. Loading and instantiating take turns; initialising,
    # stepping and freeing run concurrently.
    loading = threading.Lock()

    def run(k):
        try:
            with loading:
                s = Slave(suspension_fmu, f"thread{k}")
            s.start()
            yaw, gamma = s.vr["bogie.yaw"], s.vr["bogie.Mz"]
            t = 0.0
            for _ in range(200):
                s.fmu.setReal([yaw], [0.001 * (k + 1)])
                s.fmu.doStep(t, 0.001)
                t += 0.001
            results[k] = s.fmu.getReal([gamma])[0]
            s.close()
        except Exception as e:  # reported below
            errors.append(e)

    threads = [threading.Thread(target=run, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
    # Each thread saw its own yaw: moments differ and grow with it.
    mz = [results[k] for k in range(4)]
    assert all(a > b for a, b in zip(mz, mz[1:])), mz


@pytest.mark.parametrize("model", FMUS)
def test_status_the_slave_cannot_give_is_discarded_and_it_steps_on(model):
    s = Slave(fmu_path(model), f"status-{model}")
    try:
        s.start()
        h = float(s.md.defaultExperiment.stepSize)
        t = 0.0
        s.fmu.doStep(t, h)
        t += h
        for kind, kind_name in KINDS.items():
            for query in ["getStatus", "getRealStatus", "getIntegerStatus", "getBooleanStatus",
                          "getStringStatus"]:
                call = getattr(s.fmu, query)
                if (query, kind) in GIVEN:
                    value = call(kind)
                    assert value == (pytest.approx(t) if kind == fmi2LastSuccessfulTime else False)
                else:
                    with pytest.raises(FMICallException) as e:
                        call(kind)
                    assert e.value.status == FMI2_DISCARD, (model, query, kind_name)
                    _, category, message = s.messages[-1]
                    assert category == "logStatusDiscard" and kind_name in message, message
                # The instance is usable: the next step is accepted.
                s.fmu.doStep(t, h)
                t += h
        assert s.fmu.getRealStatus(fmi2LastSuccessfulTime) == pytest.approx(t)
        assert not s.errors(), s.errors()
    finally:
        s.close()
