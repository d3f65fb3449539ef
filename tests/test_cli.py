"""Tests of the ``cpgwalk`` command line (in-process, via ``main``) and of the Fig. 5 plotting helpers."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from cpgwalk import cli
from cpgwalk.cli import main
from cpgwalk.config import load_config
from cpgwalk.core import layout as L
from cpgwalk.params import build_params
from cpgwalk.plots import FIG5_FILES, fig5, leg_cycles, mean_joint_cycle, rms_vs_winter
from cpgwalk.reference import winter_cycle
from cpgwalk.sim.model import body_weight_N
from cpgwalk.sim.trajectory import Trajectory

REPO = Path(__file__).resolve().parents[1]
PAPER = str(REPO / "configs" / "paper.yaml")
REQUIRED = ("status", "time_walked_s", "distance_m", "mean_speed_mps", "gait_cycle_s", "gait_cycle_std_s",
            "stance_fraction")


# ------------------------------------------------------------------------------------------ helpers
def synthetic_walk(P: np.ndarray, seconds: float = 3.5, cycle_s: float = 1.0, dt: float = 1e-3) -> Trajectory:
    """A fake trajectory that repeats Winter's App. A cycle exactly (right heel contact at t = 0, 1, 2, ...)."""
    ref = winter_cycle("appendixA")
    t = np.round(np.arange(0.0, seconds + dt / 2, dt), 9)
    n = len(t)

    def at(key: str, shift: float) -> np.ndarray:
        y = np.nan_to_num(np.asarray(ref[key], float))
        return np.interp(((t / cycle_s + shift) % 1.0) * 100.0, ref["pct"], y)

    q = np.zeros((n, 9))
    q[:, 0], q[:, 1] = 1.4 * t, 0.88
    for leg, shift in ((0, 0.0), (1, 0.5)):
        for k, j in enumerate(("hip", "knee", "ankle")):
            q[:, 3 + 3 * leg + k] = at(j, shift)
    bw = body_weight_N(P)
    grf = np.zeros((n, 2, 2))
    for leg, shift in ((0, 0.0), (1, 0.5)):
        grf[:, leg, 0], grf[:, leg, 1] = at("grf_x", shift) * bw, at("grf_y", shift) * bw
    act = np.zeros((n, 18))
    act[:, :9] = 0.5 + 0.4 * np.sin(2 * np.pi * t / cycle_s)[:, None]
    com = np.zeros((n, 4))
    com[:, 0], com[:, 1], com[:, 2] = 1.4 * t, 0.95, 1.4 + 0.05 * np.sin(4 * np.pi * t)
    ev = []
    for k in range(int(seconds / cycle_s) + 1):
        for leg, shift in ((0, 0.0), (1, 0.5)):
            tc, to = (k + shift) * cycle_s, (k + shift + 0.609) * cycle_s
            if tc <= seconds:
                ev.append((tc, leg, L.EV_CONTACT, 0.0))
            if to <= seconds:
                ev.append((to, leg, L.EV_OFF, 0.0))
    ev = np.array(sorted(ev), float)
    z = np.zeros((n, 18))
    return Trajectory(t=t, q=q, qd=np.zeros_like(q), phi=np.zeros((n, 2)), act=act, force=z, mov=z, pos=z,
                      grf=grf, com=com, events=ev, status="walking", end_time=float(t[-1]), start_time=0.0)


@pytest.fixture(scope="module")
def P() -> np.ndarray:
    return build_params(load_config(PAPER))


@pytest.fixture(scope="module")
def short_run(tmp_path_factory) -> tuple[int, Path]:
    out = tmp_path_factory.mktemp("run") / "paper"
    rc = main(["simulate", PAPER, "--seconds", "0.5", "--out", str(out), "--quiet",
               "--save-state", str(out.parent / "final_state.npz")])
    return rc, out


# ------------------------------------------------------------------------------------------ simulate
def test_simulate_writes_every_output(short_run):
    rc, out = short_run
    assert rc == 0
    expected = {"trajectory.npz", "summary.json", "config.resolved.yaml", *FIG5_FILES.values()}
    names = {p.name for p in out.iterdir()}
    assert expected <= names
    assert not [n for n in names if n.startswith(".") or n.endswith(".tmp")], names  # no temp files left
    for n in expected:
        assert (out / n).stat().st_size > 0, n
    for n in FIG5_FILES.values():
        assert (out / n).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", n
    assert (out.parent / "final_state.npz").exists()


def test_simulate_summary_keys(short_run):
    _, out = short_run
    s = json.loads((out / "summary.json").read_text())
    for k in REQUIRED:
        assert k in s, k
    assert s["status"] in ("walking", "fell", "diverged")
    assert 0 < s["time_walked_s"] <= 0.5 + 1e-9
    assert set(s["rms_vs_winter_rad"]) == {"hip", "knee", "ankle"}
    assert set(s["rms_segments_rad"]) == {"thigh", "trunk", "hip_symmetric_trunk"}
    assert s["config"] == "paper" and s["phase_reset"] == "both"
    assert s["dt_s"] == pytest.approx(1e-4)
    assert s["wall_time_s"] > 0 and s["real_time_factor"] > 0


def test_simulate_outputs_reload(short_run):
    _, out = short_run
    tr = Trajectory.load(out / "trajectory.npz")
    assert tr.q.shape[1] == 9 and len(tr.t) > 10
    cfg = load_config(out / "config.resolved.yaml")
    assert cfg.name == "paper"


def test_set_and_phase_reset_are_applied(tmp_path):
    out = tmp_path / "o"
    rc = main(["simulate", PAPER, "--seconds", "0.05", "--out", str(out), "--quiet", "--no-plots",
               "--phase-reset", "none", "--set", "nervous.K_phi=2.0", "--set", "integrator.record_dt_s=2e-3"])
    assert rc == 0
    cfg = load_config(out / "config.resolved.yaml")
    assert cfg.nervous.K_phi == 2.0
    assert cfg.nervous.phase_reset.mode == "none"
    assert cfg.integrator.record_dt_s == pytest.approx(2e-3)
    s = json.loads((out / "summary.json").read_text())
    assert s["phase_reset"] == "none" and s["overrides"]["nervous.K_phi"] == 2.0
    assert not list(out.glob("*.png"))


def test_default_out_dir(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(["simulate", PAPER, "--seconds", "0.02", "--quiet", "--no-plots", "--phase-reset", "off"]) == 0
    assert (tmp_path / "runs" / "paper-off" / "summary.json").exists()


@pytest.mark.parametrize("setting, key", [
    ("nervous.weights.IL=[0, -0.5, 0, 0, 0]", "nervous.weights.IL[1]"),
    ("integrator.dt_s=3e-4", "nervous.phase_reset.tau_tactile_s"),
    ("nervous.K_phi=abc", "nervous.K_phi"),
    ("nervous.no_such_key=1", "no_such_key"),
])
def test_bad_set_exits_2_and_writes_nothing(tmp_path, capsys, setting, key):
    out = tmp_path / "out"
    rc = main(["simulate", PAPER, "--seconds", "0.1", "--out", str(out), "--quiet", "--set", setting])
    assert rc == 2
    err = capsys.readouterr().err.strip()
    assert key in err
    assert len(err.splitlines()) == 1
    assert not out.exists() or not any(out.iterdir())


def test_bad_config_and_bad_set_syntax(tmp_path, capsys):
    out = tmp_path / "out"
    assert main(["simulate", str(tmp_path / "missing.yaml"), "--out", str(out), "--quiet"]) == 2
    assert "not found" in capsys.readouterr().err
    assert main(["simulate", PAPER, "--out", str(out), "--quiet", "--set", "nervous.K_phi"]) == 2
    assert "key=value" in capsys.readouterr().err
    assert main(["simulate", PAPER, "--out", str(out), "--quiet", "--phase-reset", "sometimes"]) == 2
    assert not out.exists()


def test_parse_set_yaml_scalars():
    d = cli.parse_set(["a=2.0", "b=1e-4", "c=true", "d=[1, 2.5]", "e=none", "f=x=y"])
    assert d == {"a": 2.0, "b": 1e-4, "c": True, "d": [1, 2.5], "e": "none", "f": "x=y"}


def _entry_points(*pairs):
    from importlib.metadata import EntryPoint

    return lambda: [EntryPoint(name, value, cli.ENTRY_POINT_GROUP) for name, value in pairs]


def test_subcommands_come_from_the_installed_entry_points():
    """tune, calibrate-reset and robustness are plugins declared in pyproject.toml, found as entry points."""
    from importlib.metadata import entry_points

    eps = {ep.name: ep.value for ep in entry_points(group=cli.ENTRY_POINT_GROUP)}
    assert eps == {"optimize": "optimize.cli:register", "robustness": "cpgwalk.experiments.cli:register"}
    pyproject = (Path(__file__).resolve().parents[1] / "pyproject.toml").read_text()
    for name, value in eps.items():
        assert f'{name} = "{value}"' in pyproject
    sub = cli.build_parser()._subparsers._group_actions[0].choices
    assert {"simulate", "configs", "view", "tune", "calibrate-reset", "robustness"} <= set(sub)
    assert "PLUGINS" not in vars(cli)  # no hard-coded module list besides the entry points


def test_no_plugins_leaves_the_builtin_commands(monkeypatch):
    monkeypatch.setattr(cli, "plugins", _entry_points())
    sub = cli.build_parser()._subparsers._group_actions[0].choices
    assert set(sub) == {"simulate", "configs", "view"}


def test_plugin_register_is_called(monkeypatch):
    import sys
    import types

    mod = types.ModuleType("cpgwalk_fake_plugin")

    def register(sub):
        p = sub.add_parser("hello")
        p.set_defaults(func=lambda args: 7)

    mod.register = register
    monkeypatch.setitem(sys.modules, "cpgwalk_fake_plugin", mod)
    monkeypatch.setattr(cli, "plugins", _entry_points(("fake", "cpgwalk_fake_plugin:register")))
    assert main(["hello"]) == 7


def test_plugin_with_broken_import_is_not_hidden(monkeypatch, tmp_path):
    import sys

    (tmp_path / "cpgwalk_broken_plugin.py").write_text("import no_such_dependency_xyz\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    monkeypatch.setattr(cli, "plugins", _entry_points(("broken", "cpgwalk_broken_plugin:register")))
    with pytest.raises(ModuleNotFoundError):
        cli.build_parser()
    sys.modules.pop("cpgwalk_broken_plugin", None)


# ------------------------------------------------------------------------------------------ RMS helper
def test_rms_zero_for_winter_itself():
    w = winter_cycle("appendixA")
    r = rms_vs_winter({"pct": w["pct"], "hip": w["hip"], "knee": w["knee"], "ankle": w["ankle"]})
    assert r == {"hip": 0.0, "knee": 0.0, "ankle": 0.0}
    r2 = rms_vs_winter({j: np.array(w[j]) for j in ("hip", "knee", "ankle")})  # default 0..100 % grid
    assert all(v == 0.0 for v in r2.values())


@pytest.mark.parametrize("c", [0.1, -0.25, 1e-3])
def test_rms_of_constant_offset_is_abs_offset(c):
    w = winter_cycle("appendixA")
    r = rms_vs_winter({"pct": w["pct"], **{j: np.asarray(w[j]) + c for j in ("hip", "knee", "ankle")}})
    for v in r.values():
        assert v == pytest.approx(abs(c), rel=1e-12, abs=1e-15)


def test_rms_hand_computed_and_nan():
    w = winter_cycle("appendixA")
    off = np.where(np.arange(101) % 2 == 0, 0.3, -0.1)  # 51 samples of 0.3, 50 of -0.1
    r = rms_vs_winter({"hip": np.asarray(w["hip"]) + off, "knee": np.full(101, np.nan)})
    assert r["hip"] == pytest.approx(math.sqrt((51 * 0.09 + 50 * 0.01) / 101))
    assert math.isnan(r["knee"]) and math.isnan(r["ankle"])


# ------------------------------------------------------------------------------------------ plots
def test_cycles_and_rms_of_synthetic_walk(P):
    tr = synthetic_walk(P)
    cyc = leg_cycles(tr, transient_s=1.0)
    assert cyc.n == 2 and not cyc.includes_transient
    np.testing.assert_allclose(cyc.start, [1.0, 2.0])
    np.testing.assert_allclose(cyc.to_pct, [60.9, 60.9], atol=1e-6)
    rms = rms_vs_winter(mean_joint_cycle(tr, cycles=cyc))
    # only the 100 % sample differs: the fake walk wraps to Winter's 0 % value, Winter's own cycle is not
    # periodic (ankle: 1.4 deg = 0.024 rad between 0 and 100 %), so RMS <= 0.025 / sqrt(101)
    assert all(v < 2.6e-3 for v in rms.values()), rms
    # the fake walk's trunk is upright (pitch 0): its trunk error is Winter's trunk line, and its thigh (= its hip)
    # misses Winter's thigh by the same line (hip = thigh - trunk, Tables A.3-A.4)
    from cpgwalk.plots import segment_rms_vs_winter
    from cpgwalk.reference import winter_segments

    mc = mean_joint_cycle(tr, cycles=cyc)
    assert np.all(mc["trunk"] == 0.0)
    seg = segment_rms_vs_winter(mc)
    line = math.sqrt(np.mean(np.asarray(winter_segments()["trunk"]) ** 2))
    assert seg["trunk"] == pytest.approx(line, abs=1e-12)
    assert seg["thigh"] == pytest.approx(line, abs=3e-3)
    # no cycle after the transient: all cycles are used and flagged
    cyc2 = leg_cycles(tr, transient_s=10.0)
    assert cyc2.n == 3 and cyc2.includes_transient


def test_fig5_synthetic_walk_and_no_cycle(P, tmp_path):
    tr = synthetic_walk(P)
    files = fig5(tr, P, tmp_path / "walk", transient_s=1.0)
    assert [f.name for f in files] == list(FIG5_FILES.values())
    assert all(f.stat().st_size > 0 for f in files)
    # a run that "fell" before completing a cycle still gets every figure
    short = synthetic_walk(P, seconds=0.6)
    short.status = "fell"
    files = fig5(short, P, tmp_path / "fell", transient_s=1.0)
    assert all(f.exists() for f in files)
    assert not [p for p in (tmp_path / "fell").iterdir() if p.name.startswith(".")]
