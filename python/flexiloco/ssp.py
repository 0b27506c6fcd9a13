"""SSP 1.0 systems on fmpy: read a SystemStructure.ssd and run it with a fixed-step master.

    python -m flexiloco.ssp SYSTEM.ssp [--stop T] [--step H] [--set COMPONENT.NAME=VALUE ...]
                                       [--out results.csv]

`read` takes an .ssp archive, a folder holding SystemStructure.ssd, or the .ssd itself, and
returns its components (instance name, FMU, connectors), connections, the values of every
ParameterBinding (an inline ssv:ParameterSet or an .ssv file) and the DefaultExperiment
(start, stop, and the communication step of the Open Simulation Platform's
FixedStepAlgorithm annotation).

`run` is a fixed-step master that does what libcosim's fixed_step_algorithm does, call for
call, so that both give the same result:

1. each component: instantiate, set the bound values of its parameters, setupExperiment(start)
   and enterInitializationMode;
2. N rounds, N the number of components: each component sets its pending inputs (bound input
   values, then values received over connections) and reads its outputs; then every
   connection copies its output's value to its input;
3. each component sets its pending inputs, exitInitializationMode, reads its outputs; the
   connections copy;
4. every communication step (Jacobi): all components set their pending inputs and step from
   t_n to t_n+1; only when all have stepped do the connections copy outputs to inputs. Inputs
   are held over a step (no input derivatives), as in libcosim.

With `gauss_seidel=True` (`--gauss-seidel`) the connections copy a component's outputs as
soon as it has stepped, so that the components after it in the system's order step with
them (Gauss–Seidel); libcosim has no such algorithm.

Time is counted in integer nanoseconds as in libcosim: t_n = n·h_ns / 1e9 with
h_ns = int(h·1e9), and doStep gets (t_n, t_n+1 − t_n), the same doubles libcosim passes.

Differences from libcosim: bound values of Enumeration variables are set (libcosim ignores
Enumerations), and every ParameterBinding of a component is applied in document order
(libcosim applies the first). Variables are named "component.variable"; component names hold
no ".".
"""

import argparse
import math
import pathlib
import shutil
import tempfile
import xml.etree.ElementTree as ET
import zipfile
from dataclasses import dataclass, field

import numpy as np
from fmpy import extract
from fmpy.fmi1 import FMICallException

from flexiloco.slave import Slave

NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
    "osp": "http://opensimulationplatform.com/SSP/OSPAnnotations",
}
TYPES = ("Real", "Integer", "Boolean", "String")


class SspError(ValueError):
    """A system description that cannot be read or run; the message names file and rule."""


@dataclass
class Component:
    name: str
    source: pathlib.Path
    connectors: dict = field(default_factory=dict)  # name -> (kind, type)
    values: dict = field(default_factory=dict)  # name -> (type, value), bindings in order


@dataclass
class Connection:
    start: tuple  # (component, output)
    end: tuple  # (component, input)


@dataclass
class System:
    name: str
    ssd: pathlib.Path
    components: dict
    connections: list
    start: float
    stop: float
    step: float
    _temp: str = None

    def close(self):
        """Removes the folder an .ssp archive was extracted to."""
        if self._temp:
            shutil.rmtree(self._temp, ignore_errors=True)
            self._temp = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def _required(node, attr, where):
    value = node.get(attr)
    if value is None:
        raise SspError(f"{where}: <{node.tag.split('}')[-1]}> needs the attribute {attr!r}")
    return value


def _parse_value(kind, text, where):
    try:
        if kind == "Real":
            return float(text)
        if kind == "Integer":
            return int(text)
        if kind == "Boolean":
            if text not in ("true", "false", "1", "0"):
                raise ValueError(text)
            return text in ("true", "1")
        return text
    except ValueError:
        raise SspError(f"{where}: {text!r} is not a {kind} value") from None


def _parameter_set(node, where):
    """(name, (type, value)) of an ssv:ParameterSet element, in document order."""
    if node.tag != f"{{{NS['ssv']}}}ParameterSet":
        raise SspError(f"{where}: expected an ssv:ParameterSet, found <{node.tag}>")
    out = []
    for p in node.findall("ssv:Parameters/ssv:Parameter", NS):
        name = _required(p, "name", where)
        typed = [(t, p.find(f"ssv:{t}", NS)) for t in TYPES]
        typed = [(t, e) for t, e in typed if e is not None]
        if len(typed) != 1:
            raise SspError(f"{where}: parameter {name!r} needs exactly one of "
                           f"ssv:{', ssv:'.join(TYPES)}")
        kind, e = typed[0]
        out.append((name, (kind, _parse_value(kind, _required(e, "value", where), where))))
    return out


def _component(node, folder, ssd):
    name = _required(node, "name", ssd)
    where = f"{ssd}: component {name!r}"
    source = folder / _required(node, "source", where)
    if not source.is_file():
        raise SspError(f"{where}: FMU {source} does not exist")
    comp = Component(name, source)
    for c in node.findall("ssd:Connectors/ssd:Connector", NS):
        cname = _required(c, "name", where)
        kinds = [t for t in TYPES if c.find(f"ssc:{t}", NS) is not None]
        comp.connectors[cname] = (_required(c, "kind", where), kinds[0] if kinds else None)
    for b in node.findall("ssd:ParameterBindings/ssd:ParameterBinding", NS):
        if b.get("source"):
            ssv = folder / b.get("source")
            try:
                root = ET.parse(ssv).getroot()
            except (OSError, ET.ParseError) as e:
                raise SspError(f"{where}: parameter file {ssv}: {e}") from None
            comp.values.update(_parameter_set(root, str(ssv)))
        else:
            for s in b.findall("ssd:ParameterValues/ssv:ParameterSet", NS):
                comp.values.update(_parameter_set(s, where))
    return comp


def read(path):
    """The system in `path` (.ssp archive, folder with SystemStructure.ssd, or .ssd file).
    Use it as a context manager (or call close()) to remove an extracted archive."""
    path = pathlib.Path(path)
    temp = None
    if path.suffix == ".ssp":
        temp = tempfile.mkdtemp(prefix="flexiloco-ssp-")
        try:
            with zipfile.ZipFile(path) as z:
                z.extractall(temp)
        except (OSError, zipfile.BadZipFile) as e:
            shutil.rmtree(temp, ignore_errors=True)
            raise SspError(f"{path}: not a readable SSP archive: {e}") from None
        ssd = pathlib.Path(temp) / "SystemStructure.ssd"
    else:
        ssd = path / "SystemStructure.ssd" if path.is_dir() else path
    try:
        return _read_ssd(ssd, temp)
    except BaseException:
        if temp:
            shutil.rmtree(temp, ignore_errors=True)
        raise


def _read_ssd(ssd, temp):
    try:
        root = ET.parse(ssd).getroot()
    except (OSError, ET.ParseError) as e:
        raise SspError(f"{ssd}: {e}") from None
    if root.tag != f"{{{NS['ssd']}}}SystemStructureDescription" or root.get("version") != "1.0":
        raise SspError(f"{ssd}: not an SSP 1.0 SystemStructureDescription")
    system = root.find("ssd:System", NS)
    if system is None:
        raise SspError(f"{ssd}: no ssd:System")
    folder = ssd.parent
    comps = {}
    for node in system.findall("ssd:Elements/ssd:Component", NS):
        c = _component(node, folder, ssd)
        comps[c.name] = c
    conns = []
    for node in system.findall("ssd:Connections/ssd:Connection", NS):
        ends = [(node.get(f"{side}Element"), _required(node, f"{side}Connector", ssd))
                for side in ("start", "end")]
        for element, connector in ends:
            if element not in comps or connector not in comps[element].connectors:
                raise SspError(f"{ssd}: connection {ends[0]} -> {ends[1]}: no connector "
                               f"{connector!r} on a component {element!r}")
        conns.append(Connection(*ends))
    exp = root.find("ssd:DefaultExperiment", NS)
    start = float(exp.get("startTime", 0.0)) if exp is not None else 0.0
    stop = float(exp.get("stopTime", "nan")) if exp is not None else math.nan
    algo = None if exp is None else exp.find(
        "ssd:Annotations/ssc:Annotation/osp:Algorithm/osp:FixedStepAlgorithm", NS)
    step = float(algo.get("baseStepSize")) if algo is not None else math.nan
    return System(_required(root, "name", ssd), ssd, comps, conns, start, stop, step, temp)


def time_points(start, stop, step):
    """The communication time points t_0 … t_n as libcosim counts them (integer ns)."""
    h_ns = int(step * 1e9)
    if h_ns <= 0:
        raise SspError(f"communication step {step} s is not positive")
    t0_ns = int(start * 1e9)
    n = -(-(int(stop * 1e9) - t0_ns) // h_ns)
    return [(t0_ns + k * h_ns) / 1e9 for k in range(n + 1)]


class _Instance:
    """One component's slave with its variables grouped by type."""

    def __init__(self, comp, folder):
        self.name = comp.name
        self.dir = extract(str(comp.source), tempfile.mkdtemp(dir=folder))
        self.slave = Slave(self.dir, comp.name)
        self.var = {v.name: v for v in self.slave.md.modelVariables}

    def typed(self, name):
        v = self.var.get(name)
        if v is None:
            raise SspError(f"component {self.name!r} has no variable {name!r}")
        kind = "Integer" if v.type == "Enumeration" else v.type
        return kind, v.valueReference, v.causality

    def set(self, values):
        """Sets {name: value}, one fmi2Set call per type; an unknown name is an error."""
        for name in values:
            self.typed(name)
        self.slave.set(values)

    def get(self, names):
        groups = {}
        for n in names:
            kind, vr, _ = self.typed(n)
            groups.setdefault(kind, ([], []))
            groups[kind][0].append(n)
            groups[kind][1].append(vr)
        f = self.slave.fmu
        getters = {"Real": f.getReal, "Integer": f.getInteger, "Boolean": f.getBoolean}
        out = {}
        for kind, (ns, vrs) in groups.items():
            out.update(zip(ns, getters[kind](vrs)))
        return out


def run(system, stop=None, step=None, overrides=None, record=None, gauss_seidel=False):
    """Runs `system` from its start to `stop` (default: the DefaultExperiment's) at the
    communication step `step` (default: its baseStepSize). `overrides` maps
    "component.variable" to values set after the bound ones. Returns (t, {"component.variable":
    array}) for `record` (default: every output connector), sampled at t_0 … t_n; the
    exchange is Jacobi, or with `gauss_seidel` Gauss–Seidel in the system's order of
    components."""
    stop = system.stop if stop is None else stop
    step = system.step if step is None else step
    if not (math.isfinite(stop) and math.isfinite(step)):
        raise SspError(f"{system.ssd}: no stop time or step (no DefaultExperiment values): "
                       "pass stop and step")
    times = time_points(system.start, stop, step)
    values = {name: {k: v for k, (_, v) in c.values.items()}
              for name, c in system.components.items()}
    for key, value in (overrides or {}).items():
        comp, _, var = key.partition(".")
        if comp not in values:
            raise SspError(f"override {key!r}: no component {comp!r}")
        values[comp][var] = value
    if record is None:
        record = [f"{c.name}.{n}" for c in system.components.values()
                  for n, (kind, _) in c.connectors.items() if kind == "output"]
    work = tempfile.mkdtemp(prefix="flexiloco-master-")
    instances = {}
    try:
        for name, comp in system.components.items():
            instances[name] = _Instance(comp, work)
        return _simulate(system, instances, values, times, record, gauss_seidel)
    finally:
        for inst in instances.values():
            inst.slave.close()
        shutil.rmtree(work, ignore_errors=True)


def _simulate(system, instances, values, times, record, gauss_seidel=False):
    pending = {}  # component -> {input: value} to set before its next call
    outputs = {name: [] for name in instances}  # output names each component reports
    for c in system.connections:
        outputs[c.start[0]].append(c.start[1])
    for key in record:
        comp, _, var = key.partition(".")
        if comp not in instances:
            raise SspError(f"record {key!r}: no component {comp!r}")
        outputs[comp].append(var)
    for name, inst in instances.items():
        params, inputs = {}, {}
        for var, value in values[name].items():
            (inputs if inst.typed(var)[2] == "input" else params)[var] = value
        try:
            inst.set(params)
            inst.slave.fmu.setupExperiment(startTime=times[0])
            inst.slave.fmu.enterInitializationMode()
        except FMICallException as e:
            raise SspError(f"component {name!r}, parameters and setup: {e}: "
                           f"{inst.slave.problems()}") from None
        pending[name] = inputs
    last = {}

    def copy(connections):
        for c in connections:
            pending[c.end[0]][c.end[1]] = last[c.start[0]][c.start[1]]

    def exchange(call, what, seidel=False):
        for name, inst in instances.items():
            try:
                inst.set(pending[name])
                pending[name] = {}
                call(inst)
                last[name] = inst.get(outputs[name])
            except FMICallException as e:
                raise SspError(f"component {name!r}, {what}: {e}: {inst.slave.problems()}"
                               ) from None
            if seidel:
                copy(c for c in system.connections if c.start[0] == name)
        if not seidel:
            copy(system.connections)

    for _ in instances:
        exchange(lambda inst: None, "initialization")
    exchange(lambda inst: inst.slave.fmu.exitInitializationMode(), "exitInitializationMode")
    rows = [[last[k.partition(".")[0]][k.partition(".")[2]] for k in record]]
    for t0, t1 in zip(times[:-1], times[1:]):
        exchange(lambda inst: inst.slave.fmu.doStep(t0, t1 - t0), f"step from t = {t0} s",
                 gauss_seidel)
        rows.append([last[k.partition(".")[0]][k.partition(".")[2]] for k in record])
    for inst in instances.values():
        inst.slave.fmu.terminate()
    data = np.array(rows, dtype=float)
    return np.array(times), {k: data[:, n] for n, k in enumerate(record)}


def _value(text, item, parser):
    """The value of a --set: true, false, an integer or a real number."""
    if text in ("true", "false"):
        return text == "true"
    try:
        return int(text) if text.lstrip("-").isdigit() else float(text)
    except ValueError:
        parser.error(f"--set {item!r}: {text!r} is not a number, true or false")


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("system", help=".ssp archive, folder or .ssd file")
    p.add_argument("--stop", type=float, default=None, help="stop time [s]")
    p.add_argument("--step", type=float, default=None, help="communication step [s]")
    p.add_argument("--set", action="append", default=[], metavar="COMPONENT.NAME=VALUE",
                   help="a value set after the bound ones (a number, true or false)")
    p.add_argument("--out", default="ssp_results.csv")
    p.add_argument("--gauss-seidel", action="store_true",
                   help="copy a component's outputs as soon as it has stepped")
    a = p.parse_args(argv)
    overrides = {}
    for item in a.set:
        key, sep, text = item.partition("=")
        if not sep:
            p.error(f"--set {item!r}: expected COMPONENT.NAME=VALUE")
        overrides[key] = _value(text, item, p)
    with read(a.system) as system:
        t, res = run(system, a.stop, a.step, overrides, gauss_seidel=a.gauss_seidel)
    names = list(res)
    table = np.column_stack([t] + [res[n] for n in names])
    # Quoted header: the variable names hold commas (wheel[1,2].Y).
    header = ",".join(f'"{n}"' for n in ["time"] + names)
    np.savetxt(a.out, table, delimiter=",", header=header, comments="")
    print(f"wrote {a.out}: {len(t)} rows of {len(names)} outputs")


if __name__ == "__main__":
    main()
