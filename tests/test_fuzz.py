"""Issue 10: property-based fuzzing of every input path (hypothesis; bounded and derandomized, so CI is fast and
reproducible).

The property, for config values (dotted ``--set`` overrides with random values), saved-state files (random
shapes, dtypes, non-finite entries, damaged bytes) and command-line arguments (simulate, calibrate-reset, tune):

* the input runs and writes a complete result whose every number is finite, or
* it exits 2 with one line on stderr (at most 3, no traceback) and writes nothing.

Every output folder of the fuzz runs is kept under one root, and ``test_no_nan_or_inf_in_any_fuzz_output`` scans
all of them at the end (each example also scans its own).
"""

from __future__ import annotations

import contextlib
import io
import itertools
import json
import math
import os
from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

from cpgwalk.cli import main
from cpgwalk.config import describe_schema

_BASE = settings(derandomize=True, deadline=None, database=None, print_blob=True,
                suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow,
                                       HealthCheck.data_too_large])


def fuzz(max_examples: int) -> settings:
    """The suite's settings with a bound on the examples (derandomized: the same examples on every run)."""
    return settings(_BASE, max_examples=max_examples)


SCHEMA_KEYS = [k for k, _, _ in describe_schema()]
COMPLETE_RUN = ("summary.json", "trajectory.npz", "config.resolved.yaml")
_counter = itertools.count()


# ============================================================================================ helpers
@pytest.fixture(scope="module")
def root(tmp_path_factory) -> Path:
    """All fuzz outputs (scanned at the end) and the shared input files."""
    r = tmp_path_factory.mktemp("fuzz")
    (r / "inputs").mkdir()
    (r / "inputs" / "afile").write_text("a file\n")
    (r / "inputs" / "emptydir").mkdir()
    (r / "out").mkdir()
    return r


def _fresh(root: Path) -> Path:
    return root / "out" / f"case{next(_counter):04d}"


def _run(argv: list[str]) -> tuple[int, str]:
    err, out = io.StringIO(), io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(out):
        rc = main(argv)
    return rc, err.getvalue()


def _finite_tree(obj, where: str) -> None:
    if isinstance(obj, float):
        assert math.isfinite(obj), where
    elif isinstance(obj, dict):
        for k, v in obj.items():
            _finite_tree(v, f"{where}.{k}")
    elif isinstance(obj, list):
        for i, v in enumerate(obj):
            _finite_tree(v, f"{where}[{i}]")


def _no_constant(name: str):
    raise AssertionError(f"non-finite JSON constant {name}")


def assert_finite_outputs(folder: Path) -> int:
    """Every number in every ``.npz``, ``.json``, ``.yaml`` and ``.csv`` under ``folder`` is finite; returns the
    number of files scanned."""
    n = 0
    for p in sorted(folder.rglob("*")):
        if not p.is_file():
            continue
        if p.suffix == ".npz":
            with np.load(p) as z:
                for k in z.files:
                    a = z[k]
                    if a.dtype.kind in "fc":
                        assert np.isfinite(a).all(), f"{p}: {k} holds {int((~np.isfinite(a)).sum())} non-finite"
        elif p.suffix == ".json":
            _finite_tree(json.loads(p.read_text(), parse_constant=_no_constant), str(p))
        elif p.suffix == ".yaml":
            _finite_tree(yaml.safe_load(p.read_text()), str(p))
        elif p.suffix == ".csv":
            for line in p.read_text().splitlines()[1:]:
                for cell in line.split(","):
                    try:
                        v = float(cell)
                    except ValueError:
                        continue
                    assert math.isfinite(v), f"{p}: {line[:80]}"
        else:
            continue
        n += 1
    return n


def check_property(rc: int, err: str, out: Path, also_absent: tuple[Path, ...] = (),
                   complete: tuple[str, ...] = COMPLETE_RUN) -> None:
    """Ran and wrote a complete, finite result (rc 0), or refused in one line and wrote nothing (rc 2)."""
    assert "Traceback" not in err, err
    if rc == 0:
        for f in complete:
            assert (out / f).is_file(), (f, err)
        assert not list(out.glob(".partial-*")), "staging folder left"
        assert_finite_outputs(out)
    else:
        assert rc == 2, (rc, err)
        lines = [ln for ln in err.splitlines() if ln.strip()]
        assert 1 <= len(lines) <= 3, err
        assert not out.exists(), (out, err)
        for p in also_absent:
            assert not p.exists(), (p, err)


# ============================================================================================ values
SPECIAL_FLOATS = [0.0, -0.0, 1.0, -1.0, 0.5, 2.0, 1e-12, 1e-4, 5e-4, 1e300, -1e300, math.nan, math.inf, -math.inf,
                  6.3, 100.0]
floats = st.one_of(st.sampled_from(SPECIAL_FLOATS), st.floats(-1e3, 1e3, allow_nan=False))
scalars = st.one_of(floats, st.integers(-10 ** 6, 10 ** 6), st.booleans(), st.none(),
                    st.text(alphabet="abc xyz./_-:", max_size=8))
values = st.one_of(scalars, st.lists(floats, max_size=5), st.dictionaries(st.sampled_from(["a", "hip", "IL"]),
                                                                          floats, max_size=2))


def _yaml_text(v) -> str:
    text = yaml.safe_dump(v, default_flow_style=True, width=1000).strip()
    return text[:-3].strip() if text.endswith("...") else text


raw_texts = st.text(alphabet="abc019.-+e[]{},: '\"!&*#|>", max_size=12)
set_values = st.one_of(values.map(_yaml_text), raw_texts)


# ===================================================================================== config values
@fuzz(70)
@given(overrides=st.lists(st.tuples(st.sampled_from(SCHEMA_KEYS), set_values), min_size=1, max_size=3))
def test_config_overrides(root, monkeypatch, overrides):
    """Random dotted overrides of any schema key: a finite run, or one line and nothing written."""
    monkeypatch.chdir(root / "inputs")
    out = _fresh(root)
    argv = ["simulate", "tuned", "--seconds", "0.05", "--quiet", "--no-plots", "--out", str(out)]
    for k, v in overrides:
        argv += ["--set", f"{k}={v}"]
    rc, err = _run(argv)
    event(f"rc {rc}")
    check_property(rc, err, out)


def _numeric_leaves(tree, prefix: str = ""):
    """(dotted key, value) of every number (or list of numbers, as ``key[i]``) of a config mapping."""
    if isinstance(tree, dict):
        for k, v in tree.items():
            yield from _numeric_leaves(v, f"{prefix}.{k}" if prefix else str(k))
    elif isinstance(tree, list) and all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in tree):
        for i, x in enumerate(tree):
            yield f"{prefix}[{i}]", float(x)
    elif isinstance(tree, (int, float)) and not isinstance(tree, bool):
        yield prefix, float(tree)


def _tuned_leaves() -> list[tuple[str, float]]:
    from cpgwalk.config import load_config, to_dict

    return [(k, v) for k, v in _numeric_leaves(to_dict(load_config("tuned")))
            if not k.startswith(("scenario.duration_s", "integrator.dt_s"))]


NUMERIC_LEAVES = _tuned_leaves()
FACTORS = [0.0, -1.0, 1e-200, 1e-6, 0.1, 0.5, 0.9, 1.1, 2.0, 10.0, 1e6, 1e200, math.nan, math.inf]


@fuzz(60)
@given(picks=st.lists(st.tuples(st.sampled_from(NUMERIC_LEAVES), st.sampled_from(FACTORS)), min_size=1, max_size=3))
def test_config_values_scaled(root, monkeypatch, picks):
    """Every numeric config value (body, nervous system, scenario) scaled by a factor from 0 and 1e-200 to 1e200
    and NaN: mostly valid configs, so the run path (and its outputs) is exercised with extreme parameters."""
    monkeypatch.chdir(root / "inputs")
    out = _fresh(root)
    argv = ["simulate", "tuned", "--seconds", "0.05", "--quiet", "--no-plots", "--out", str(out)]
    for (k, v), f in picks:
        val = v * f if f == f else f
        argv += ["--set", f"{k}={_yaml_text(float(val))}"]
    rc, err = _run(argv)
    event(f"rc {rc}")
    check_property(rc, err, out)


# ======================================================================================= state files
@pytest.fixture(scope="module")
def good_state(root):
    from cpgwalk import Simulator

    sim = Simulator.from_config("tuned")
    sim.step(200)
    p = root / "inputs" / "good.npz"
    sim.get_state().save(p)
    return dict(np.load(p)), p.read_bytes()


def _field(draw, a: np.ndarray):
    kind = draw(st.sampled_from(["nonfinite", "nonfinite", "shape", "dtype", "dtype", "scalar", "empty", "missing"]))
    if kind == "nonfinite":
        b = a.astype(float).copy()
        idx = draw(st.integers(0, b.size - 1))
        b.flat[idx] = draw(st.sampled_from([math.nan, math.inf, -math.inf]))
        return b
    if kind == "shape":
        shape = draw(st.lists(st.integers(0, 60), min_size=1, max_size=3))
        return np.zeros(shape)
    if kind == "dtype":
        dt = draw(st.sampled_from(["int64", "bool", "complex128", "float32", "U1"]))
        return np.zeros(a.shape, dtype=dt)
    if kind == "scalar":
        return np.array(draw(floats))
    if kind == "empty":
        return np.zeros((0,))
    return None


@st.composite
def state_files(draw, good):
    z, raw = good
    how = draw(st.sampled_from(["good", "fields", "fields", "fields", "truncate", "flip"]))
    if how == "good":
        return raw
    if how == "truncate":
        return raw[:draw(st.integers(0, len(raw) - 1))]
    if how == "flip":
        b = bytearray(raw)
        for _ in range(draw(st.integers(1, 4))):
            i = draw(st.integers(0, len(b) - 1))
            b[i] ^= draw(st.integers(1, 255))
        return bytes(b)
    damaged = draw(st.lists(st.sampled_from(["x", "D", "pos_buf", "tac_buf", "dt", "version", "nx"]), max_size=2,
                            unique=True))
    fields = {}
    for k, a in z.items():
        v = _field(draw, a) if k in damaged else a
        if v is not None:
            fields[k] = v
    buf = io.BytesIO()
    np.savez(buf, **fields)
    return buf.getvalue()


@pytest.fixture(scope="module")
def fuzz_sim():
    from cpgwalk import Simulator

    return Simulator.from_config("tuned")


@fuzz(200)
@given(data=st.data())
def test_state_files_api(root, good_state, fuzz_sim, data):
    """``SimState.load`` + ``Simulator.reset``: refused with a one-line StateError naming the file, or a state that
    steps and records only finite numbers."""
    from cpgwalk.config import ConfigError
    from cpgwalk.sim.state import SimState

    blob = data.draw(state_files(good_state))
    p = root / "inputs" / f"s{next(_counter):04d}.npz"
    p.write_bytes(blob)
    try:
        state = SimState.load(p)
        fuzz_sim.reset(state)
    except (ConfigError, FileNotFoundError) as exc:
        msg = str(exc)
        assert "\n" not in msg and p.name in msg, msg
        event("refused")
        return
    event("loaded and ran")
    traj = fuzz_sim.rollout(0.02)
    for k in ("t", "q", "qd", "phi", "act", "force", "grf", "com"):
        assert np.isfinite(getattr(traj, k)).all(), k
    assert np.isfinite(fuzz_sim.state.x).all()


@fuzz(25)
@given(data=st.data())
def test_state_files_cli(root, good_state, monkeypatch, data):
    """The same files as ``scenario.initial_state`` of ``cpgwalk simulate`` (with --save-state)."""
    monkeypatch.chdir(root / "inputs")
    blob = data.draw(state_files(good_state))
    p = root / "inputs" / f"c{next(_counter):04d}.npz"
    p.write_bytes(blob)
    out = _fresh(root)
    saved = out.parent / f"{out.name}-state.npz"
    rc, err = _run(["simulate", "tuned", "--set", f"scenario.initial_state={p}", "--seconds", "0.03", "--quiet",
                    "--no-plots", "--out", str(out), "--save-state", str(saved)])
    event(f"rc {rc}")
    check_property(rc, err, out, also_absent=(saved,))
    if rc == 0:
        assert saved.is_file()


# ====================================================================================== CLI arguments
NUMBERS = st.one_of(st.sampled_from(["0.05", "0.02", "1e-6", "0", "-1", "nan", "inf", "-inf", "1e9", "1e5", "abc",
                                     "", "0x10", "1e-4", "1e300", "-0"]), st.floats(-0.1, 0.1).map(repr))


def _out_kind(root: Path, kind: str) -> Path:
    inp = root / "inputs"
    return {"fresh": _fresh(root), "nested": _fresh(root) / "a" / "b", "file": inp / "afile",
            "under-file": inp / "afile" / "x", "emptydir": inp / "emptydir"}[kind]


OUT_KINDS = st.sampled_from(["fresh", "fresh", "nested", "file", "under-file"])


@fuzz(60)
@given(seconds=NUMBERS, transient=NUMBERS, out_kind=OUT_KINDS,
       state_kind=st.sampled_from([None, None, "fresh", "file", "under-file", "emptydir"]),
       mode=st.sampled_from([None, "none", "both", "off", "contact", "bogus"]))
def test_simulate_arguments(root, monkeypatch, seconds, transient, out_kind, state_kind, mode):
    monkeypatch.chdir(root / "inputs")
    out = _out_kind(root, out_kind)
    before = sorted(p.name for p in (root / "inputs").iterdir())
    argv = ["simulate", "tuned", "--seconds", seconds, "--transient", transient, "--quiet", "--no-plots", "--out",
            str(out)]
    saved = None
    if state_kind is not None:
        saved = _out_kind(root, state_kind)
        saved = saved.with_suffix(".npz") if state_kind == "fresh" else saved
        argv += ["--save-state", str(saved)]
    if mode is not None:
        argv += ["--phase-reset", mode]
    rc, err = _run(argv)
    event(f"rc {rc}")
    if out_kind in ("file", "under-file"):
        assert rc == 2, err
    if rc == 0:
        check_property(rc, err, out)
        if saved is not None:
            assert saved.is_file()
    else:
        fresh = [saved] if state_kind in ("fresh",) else []
        check_property(rc, err, out if out_kind in ("fresh", "nested") else root / "nothing-here", tuple(fresh))
        if out_kind == "nested":
            assert not out.parent.parent.exists(), err  # no folder of the nesting left either
        assert sorted(p.name for p in (root / "inputs").iterdir()) == before, err


@fuzz(20)
@given(seconds=st.sampled_from(["0.05", "1e-6", "-1", "nan", "inf", "0", "1e9", "x"]),
       dt=st.sampled_from([None, "0", "-1e-4", "nan", "5e-4", "1e-4", "3e-4", "0.02"]),
       transient=st.sampled_from(["0", "3", "-1", "nan"]), out_kind=OUT_KINDS)
def test_calibrate_reset_arguments(root, monkeypatch, seconds, dt, transient, out_kind):
    monkeypatch.chdir(root / "inputs")
    out = _out_kind(root, out_kind)
    out = out.with_suffix(".yaml") if out_kind in ("fresh", "nested") else out
    argv = ["calibrate-reset", "tuned", "--seconds", seconds, "--transient", transient, "--out", str(out)]
    if dt is not None:
        argv += ["--dt", dt]
    rc, err = _run(argv)
    event(f"rc {rc}")
    assert "Traceback" not in err
    if rc == 0:
        assert out.is_file()
        _finite_tree(yaml.safe_load(out.read_text()), str(out))
    else:
        assert rc == 2, (rc, err)
        assert 1 <= len([ln for ln in err.splitlines() if ln.strip()]) <= 3, err
        if out_kind in ("fresh", "nested"):
            assert not out.exists(), err
            assert out_kind == "fresh" or not out.parent.parent.exists(), err


@fuzz(14)
@given(dt=st.sampled_from([None, "0", "nan", "-1", "5e-4", "1e-9"]),
       generations=st.sampled_from([None, "1", "0", "-2", "x"]),
       popsize=st.sampled_from([None, "1", "3", "-1"]),
       scheduler=st.sampled_from([None, None, "tcp://127.0.0.1:1", "nonsense://", "tcp://:"]),
       out_kind=OUT_KINDS)
def test_tune_arguments(root, monkeypatch, dt, generations, popsize, scheduler, out_kind):
    monkeypatch.chdir(root / "inputs")
    tune_cfg = root / "inputs" / "tiny_tune.yaml"
    if not tune_cfg.exists():
        tune_cfg.write_text(yaml.safe_dump({
            "space": {"include": ["K_phi"]}, "objective": {"seconds": 0.1, "transient_s": 0.02},
            "run": {"generations": 1, "popsize": 2, "seed": 1, "dt_s": 5e-4, "plot_every": 0}}))
    out = _out_kind(root, out_kind)
    argv = ["tune", "paper", "--tune-config", str(tune_cfg), "--out", str(out), "--workers", "1", "--quiet"]
    for flag, v in (("--dt", dt), ("--generations", generations), ("--popsize", popsize),
                    ("--scheduler", scheduler)):
        if v is not None:
            argv += [flag, v]
    rc, err = _run(argv)
    event(f"rc {rc}")
    assert "Traceback" not in err
    if rc == 0:
        for f in ("run.json", "checkpoint.pkl", "log.csv", "evals.csv", "best.yaml"):
            assert (out / f).is_file(), f
        assert_finite_outputs(out)
    else:
        assert rc == 2, (rc, err)
        assert 1 <= len([ln for ln in err.splitlines() if ln.strip()]) <= 3, err
        if out_kind in ("fresh", "nested"):
            assert not out.exists(), err
            assert out_kind == "fresh" or not out.parent.parent.exists(), err


# ============================================================================================== scan
def test_no_nan_or_inf_in_any_fuzz_output(root):
    """Scan every file the fuzz runs above wrote (and make a few if this test runs alone)."""
    if not any((root / "out").iterdir()):
        for k, v in (("nervous.K_phi", "1e3"), ("scenario.push.force_N", "-1e300"), ("body.gravity_m_s2", "100")):
            out = _fresh(root)
            rc, err = _run(["simulate", "tuned", "--seconds", "0.05", "--quiet", "--no-plots", "--out", str(out),
                            "--set", f"{k}={v}"])
            check_property(rc, err, out)
    runs = [p for p in (root / "out").rglob("summary.json")]
    n = assert_finite_outputs(root / "out")
    assert n >= len(runs)
    assert not list((root / "out").rglob(".partial-*"))
    if os.environ.get("FUZZ_REPORT"):
        print(f"scanned {n} files of {len(runs)} complete runs")
