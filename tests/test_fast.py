"""The fast integration mode (issue 9): integrator.fast_dt_s, --fast on simulate / tune / robustness, and the
automatic 0.1 ms confirmation of tuning and of the robustness suite."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import pytest

from cpgwalk.cli import main
from cpgwalk.config import ConfigError, load_config, to_dict
from cpgwalk.experiments.cache import cell_key, without_fast_step
from cpgwalk.fast import REFERENCE_DT_S, fast_info, fast_overrides

ROOT = Path(__file__).resolve().parents[1]
STIFF = str(ROOT / "configs" / "tuned_stiff.yaml")  # the default up to session 8: the fidelity study's gait, these pins


def test_fast_step_is_the_studys_choice_and_checked():
    cfg = load_config(STIFF)
    assert cfg.integrator.dt_s == REFERENCE_DT_S
    study = json.loads((ROOT / "docs" / "fidelity" / "fidelity.json").read_text())
    for name in ("tuned_stiff", "tuned_knee"):  # each shipped gait carries the largest step its own study passes
        assert load_config(name).integrator.fast_dt_s == study["choice"]["per_config"][name]
        v = study["choice"]["per_step"][f"{study['choice']['per_config'][name]:g}"]
        assert not [r for r in v["reasons"] if r.startswith(name + ":") or r.startswith(name + "/")]
    assert study["choice"]["fast_dt_s"] == min(study["choice"]["per_config"].values())  # one step for all
    for name, study_file, key in (("tuned_resets", "fidelity_resets.json", "tuned_resets"),
                                  ("tuned", "fidelity_tuned.json", "tuned"),
                                  ("tuned_effort", "fidelity_effort.json", "tuned"),
                                  ("tuned_window_effort", "fidelity_window_effort.json", "tuned_window_effort"),
                                  ("tuned_fit", "fidelity_fit.json", "tuned"),
                                  ("tuned_vmax", "fidelity_vmax.json", "tuned"),
                                  ("tuned_cocontraction", "fidelity_cocontraction.json", "tuned"),
                                  ("tuned_heel", "fidelity_heel.json", "tuned")):  # run when it was the default
        own = json.loads((ROOT / "docs" / "fidelity" / study_file).read_text())  # each gait's own study
        assert load_config(name).integrator.fast_dt_s == own["choice"]["per_config"][key]
        v = own["choice"]["per_step"][f"{own['choice']['per_config'][key]:g}"]
        assert v["passes"] and not v["reasons"]
    old = json.loads((ROOT / "docs" / "fidelity" / "fidelity_tuned_nonneutral.json").read_text())
    assert load_config("tuned_nonneutral").integrator.fast_dt_s == old["choice"]["fast_dt_s"]
    over = fast_overrides(STIFF, {"nervous.phase_reset.mode": "none"})
    assert over == {"nervous.phase_reset.mode": "none", "integrator.dt_s": cfg.integrator.fast_dt_s}
    with pytest.raises(ConfigError, match="exclude each other"):
        fast_overrides(STIFF, {"integrator.dt_s": 2e-4})
    with pytest.raises(ConfigError, match=r"--fast \(integrator.fast_dt_s = 0.003 s\).*whole number"):
        fast_overrides(STIFF, {"integrator.fast_dt_s": 3e-3})
    info = fast_info(load_config(STIFF, over), True)
    assert info["fast"] and info["dt_s"] == cfg.integrator.fast_dt_s and info["reference_dt_s"] == 1e-4


def test_fast_step_changes_no_cache_key_or_run_hash():
    from optimize.records import config_hash

    cfg = load_config(STIFF)
    d = to_dict(cfg)
    old = without_fast_step(d)
    assert "fast_dt_s" not in old["integrator"] and "fast_dt_s" in d["integrator"]
    assert cell_key("push", d, {}, {}) == cell_key("push", old, {}, {})
    other = load_config(STIFF, {"integrator.fast_dt_s": 2.5e-4})
    assert config_hash(other) == config_hash(cfg)
    assert config_hash(load_config(STIFF, {"integrator.dt_s": 5e-4})) != config_hash(cfg)


def test_simulate_fast_records_the_step(tmp_path):
    out = tmp_path / "run"
    assert main(["simulate", STIFF, "--seconds", "0.3", "--fast", "--out", str(out), "--no-plots", "--quiet"]) == 0
    s = json.loads((out / "summary.json").read_text())
    fast = load_config(STIFF).integrator.fast_dt_s
    assert s["dt_s"] == fast and s["integration"]["fast"] is True and s["integration"]["fast_dt_s"] == fast
    bad = tmp_path / "bad"
    assert main(["simulate", STIFF, "--fast", "--set", "integrator.dt_s=2e-4", "--out", str(bad), "--quiet"]) == 2
    assert not bad.exists()


def _push_outcomes(tmp_path: Path, dt: float, grid: str, modes: str) -> dict[tuple[str, float, float], str]:
    from cpgwalk.experiments.context import read_csv
    from cpgwalk.experiments.run import Settings, run_experiments

    out = tmp_path / f"dt{dt:g}"
    s = Settings(modes=modes, grid=grid, seeds=1, widen="off", reset_phases="config",
                 overrides={"integrator.dt_s": dt}, workers=1, figures=False, quiet=True)
    run_experiments([STIFF], "grid", out, s)
    return {(r["mode"], float(r["impulse_Ns"]), float(r["timing_pct"])): r["outcome"]
            for r in read_csv(out / "grid" / "results.csv")}


# Pinned from docs/fidelity/fidelity.json, configs/tuned_stiff.yaml (the full protocol: warm-up 5 s, window 10 s, the
# config's reset phases): the same outcome at 0.1 ms and at the fast step.
PINNED_SMALL = {("both", -8.0, 0.0): "fell_early", ("both", -4.0, 0.0): "walked"}
PINNED_SLOW = {("none", -10.0, 40.0): "fell_early", ("none", -8.0, 20.0): "walked", ("off", -10.0, 80.0): "fell_late",
               ("off", -8.0, 40.0): "fell_early", ("both", -10.0, 40.0): "fell_early", ("both", -6.0, 60.0): "walked"}


def _check_pinned(tmp_path: Path, pinned: dict, whole_grid: bool) -> None:
    fast = load_config(STIFF).integrator.fast_dt_s
    assert fast > REFERENCE_DT_S
    for mode in sorted({k[0] for k in pinned}):
        cells = [k for k in pinned if k[0] == mode]
        grid = (f"impulse={','.join(sorted({f'{k[1]:g}' for k in cells}))}; "
                f"timing={','.join(sorted({f'{k[2]:g}' for k in cells}))}")
        ref = _push_outcomes(tmp_path / f"{mode}_ref", REFERENCE_DT_S, grid, mode)
        got = _push_outcomes(tmp_path / f"{mode}_fast", fast, grid, mode)
        for k in cells:
            assert ref[k] == pinned[k], (k, ref[k])
            assert got[k] == pinned[k], (k, got[k])
        if whole_grid:
            assert got == ref  # every cell of the small grid agrees, not only the pinned ones


def test_fast_step_reproduces_pinned_push_cells(tmp_path):
    _check_pinned(tmp_path, PINNED_SMALL, whole_grid=True)


@pytest.mark.slow
def test_fast_step_reproduces_more_pinned_push_cells(tmp_path):
    _check_pinned(tmp_path, PINNED_SLOW, whole_grid=False)


def test_tune_fast_confirms_at_reference_step(tmp_path):
    out = tmp_path / "tune"
    rc = main(["tune", STIFF, "--tune-config", str(ROOT / "configs" / "tune_smoke.yaml"), "--out", str(out),
               "--generations", "1", "--popsize", "3", "--workers", "1", "--fast", "--confirm-top", "2", "--quiet"])
    assert rc == 0
    fast = load_config(STIFF).integrator.fast_dt_s
    run = json.loads((out / "run.json").read_text())
    assert run["fast"] is True and run["dt_s"] == fast and run["integration"]["fast_dt_s"] == fast
    conf = run["confirmation"]
    assert conf["reference_dt_s"] == REFERENCE_DT_S and conf["n"] == 2 and "chosen" in conf
    with open(out / "confirm.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == 2 and all(r["cost_fast"] and r["cost_reference"] for r in rows)
    assert load_config(out / "best.yaml").integrator.dt_s == REFERENCE_DT_S
    assert load_config(out / "best_fast.yaml").integrator.dt_s == fast
    assert "confirmation" in json.loads((out / "best.json").read_text())
    assert main(["tune", STIFF, "--out", str(tmp_path / "t2"), "--fast", "--dt", "2e-4", "--quiet"]) == 2
    assert not (tmp_path / "t2").exists()


def test_robustness_fast_confirms_at_reference_step(tmp_path):
    out = tmp_path / "rob"
    rc = main(["robustness", STIFF, "--experiment", "grid", "--out", str(out), "--grid", "tiny", "--seconds", "2",
               "--warmup", "2", "--seeds", "1", "--widen", "off", "--modes", "none", "--workers", "1",
               "--reset-phases", "config", "--fast", "--confirm-cells", "2", "--no-figures", "--quiet"])
    assert rc == 0
    run = json.loads((out / "run.json").read_text())
    assert run["integration"]["fast"] is True and run["configs"][0]["dt_s"] == load_config(STIFF).integrator.fast_dt_s
    conf = run["confirmation"]
    assert conf["reference_dt_s"] == REFERENCE_DT_S and conf["grid"]["cells"] == 2
    assert json.loads((out / "confirm" / "summary.json").read_text())["grid"]["agree"] == conf["grid"]["agree"]
    assert main(["robustness", STIFF, "--experiment", "grid", "--out", str(tmp_path / "r2"), "--fast",
                 "--confirm-cells", "0"]) == 2
    assert not (tmp_path / "r2").exists()


def test_pick_cells_boundary_first():
    from cpgwalk.experiments.confirm import pick_cells

    rows = [{"impulse_Ns": i, "timing_pct": t, "outcome": "walked" if i < 3 else "fell_early"}
            for i in (1, 2, 3, 4, 5) for t in (0, 50)]
    got = pick_cells(rows, 5)
    assert got[:4] == [(2.0, 0.0), (2.0, 50.0), (3.0, 0.0), (3.0, 50.0)] and len(got) == 5
    assert len(pick_cells(rows, 100)) == 10
