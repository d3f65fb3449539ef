"""The shipped configs are found by name from any directory, listed by ``cpgwalk configs``, packaged in the wheel
(one copy: ``configs/`` of the source tree), and the wheel works from an empty directory."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

from cpgwalk import shipped
from cpgwalk.cli import main
from cpgwalk.config import ConfigError, load_config

REPO = Path(__file__).resolve().parents[1]
EXPECTED = {"paper", "tuned", "tuned_stiff", "tune", "tune_walk", "tune_smoke", "body/winter_h0918", "body/song_geyer",
            "body/gait2d"}


@pytest.fixture
def elsewhere(tmp_path, monkeypatch) -> Path:
    """An empty working directory outside the source tree."""
    d = tmp_path / "elsewhere"
    d.mkdir()
    monkeypatch.chdir(d)
    return d


# ------------------------------------------------------------------------------------------ lookup
def test_the_source_tree_configs_are_the_shipped_ones():
    # in the source tree (editable install, PYTHONPATH) the one copy is configs/; a wheel has cpgwalk/configs
    d = shipped.configs_dir()
    assert d in (REPO / "configs", Path(shipped.__file__).resolve().parent / "configs")
    assert EXPECTED <= set(shipped.names())
    on_disk = {p.relative_to(d).with_suffix("").as_posix() for p in d.rglob("*.yaml")}
    assert set(shipped.names()) == on_disk


@pytest.mark.parametrize("spelling", ["tuned", "tuned.yaml", "configs/tuned.yaml"])
def test_load_config_by_name_from_any_directory(elsewhere, spelling):
    cfg = load_config(spelling)
    assert cfg.name == "tuned"
    assert shipped.resolve(spelling) == shipped.configs_dir() / "tuned.yaml"


def test_paper_by_name_resolves_its_body_preset_from_the_shipped_folder(elsewhere):
    assert load_config("paper").body == load_config(REPO / "configs" / "paper.yaml").body


def test_a_users_config_may_name_a_shipped_body_preset(elsewhere):
    text = (REPO / "configs" / "paper.yaml").read_text()
    assert "body: body/winter_h0918.yaml" in text
    (elsewhere / "mine.yaml").write_text(text.replace("name: paper", "name: mine"))
    cfg = load_config("mine.yaml")
    assert cfg.name == "mine" and cfg.body == load_config("paper").body
    (elsewhere / "short.yaml").write_text(text.replace("body: body/winter_h0918.yaml", "body: body/song_geyer"))
    assert load_config("short.yaml").body.preset == "song_geyer"  # a shipped name without .yaml


def test_a_file_beside_the_config_wins_over_the_shipped_preset(elsewhere):
    text = (REPO / "configs" / "paper.yaml").read_text()
    (elsewhere / "mine.yaml").write_text(text)
    body = (REPO / "configs" / "body" / "winter_h0918.yaml").read_text()
    (elsewhere / "body").mkdir()
    (elsewhere / "body" / "winter_h0918.yaml").write_text(body.replace("preset: winter_h0918", "preset: my_copy"))
    assert load_config("mine.yaml").body.preset == "my_copy"


def test_a_local_file_wins_over_the_shipped_name(elsewhere):
    text = (REPO / "configs" / "paper.yaml").read_text().replace("name: paper", "name: local_paper")
    (elsewhere / "paper.yaml").write_text(text.replace("body: body/winter_h0918.yaml", "body: body/gait2d.yaml"))
    assert load_config("paper.yaml").name == "local_paper"   # the file in the working directory
    assert load_config("paper").name == "paper"              # no file called "paper": the shipped one


def test_unknown_name_is_one_line_listing_the_names(elsewhere):
    with pytest.raises(ConfigError) as ei:
        load_config("tunde")
    msg = str(ei.value)
    assert "\n" not in msg and "tunde" in msg
    for n in ("paper", "tuned", "body/winter_h0918", "cpgwalk configs"):
        assert n in msg


def test_unknown_body_preset_lists_the_body_presets(elsewhere):
    (elsewhere / "mine.yaml").write_text("name: mine\nbody: body/nobody.yaml\n")
    with pytest.raises(ConfigError) as ei:
        load_config("mine.yaml")
    msg = str(ei.value)
    assert "\n" not in msg and "body/nobody.yaml" in msg and "mine.yaml" in msg
    assert "body/winter_h0918" in msg and "tune_walk" not in msg


def test_names_that_cannot_be_shipped():
    for bad in ("", "/etc/passwd", "../configs/tuned", "body/../tuned", "configs"):
        assert shipped.find(bad) is None, bad


def test_tuning_configs_by_name(elsewhere):
    from optimize.settings import load_settings, settings_hash

    assert settings_hash(load_settings("tune")) == settings_hash(load_settings(REPO / "configs" / "tune.yaml"))
    assert load_settings("tune_smoke").run.generations == load_settings(REPO / "configs" / "tune_smoke.yaml"
                                                                        ).run.generations


def test_env_default_config_is_the_shipped_tuned(elsewhere):
    import gymnasium as gym

    from cpgwalk.envs.walk import DEFAULT_CONFIG

    assert DEFAULT_CONFIG == shipped.configs_dir() / "tuned.yaml" and DEFAULT_CONFIG.is_file()
    env = gym.make("cpgwalk/CPGWalk-v0")
    assert env.unwrapped.config.name == "tuned"
    env.close()


# ------------------------------------------------------------------------------------------ command line
def test_cpgwalk_configs_lists_every_name_with_a_description(capsys):
    assert main(["configs"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert str(shipped.configs_dir()) in out[0]
    rows = {line.split()[0]: line.split(None, 1)[1] for line in out[1:] if line.startswith("  ")}
    assert set(rows) == set(shipped.names())
    assert rows["paper"].startswith("Aoi, Ogihara")
    assert rows["body/winter_h0918"].startswith("Default body preset")
    assert rows["tuned_stiff"].startswith("The default configs/tuned.yaml up to session 8")  # the renamed old default
    assert rows["tuned_heel"].startswith("The default configs/tuned.yaml of sessions 9-10")  # and the next one
    assert all(len(line) <= 130 for line in out[1:] if line.startswith("  "))
    groups = [line for line in out[1:] if not line.startswith("  ")]
    assert [g.split(" (")[0] for g in groups] == ["model configs", "body presets", "tuning configs",
                                                  "tuning pipelines"]
    # grouped by kind: paper and tuned under the model configs, the body presets and tuning configs after
    kinds = {n: k for n, k, _ in shipped.table()}
    assert {n for n, k in kinds.items() if k == "model"} == {"paper", "tuned", "tuned_heel", "tuned_stiff",
                                                                     "tuned_nonneutral", "tuned_knee", "tuned_ankle",
                                                                     "tuned_resets", "tuned_cocontraction",
                                                                     "tuned_vmax", "tuned_fit", "tuned_effort",
                                                                     "tuned_window_effort", "tuned_compass",
                                                                     "tuned_symmetric"}
    assert {"body/winter_h0918", "body/winter_h0918_vmax20"} <= {n for n, k in kinds.items() if k == "body"}
    assert {n for n, k in kinds.items() if k == "body"} == {n for n in shipped.names() if n.startswith("body/")}
    assert {n for n, k in kinds.items() if k == "tune"} == {n for n in shipped.names() if n.startswith("tune")
                                                             and not n.startswith("tuned")}
    assert {n for n, k in kinds.items() if k == "pipeline"} == {"pipeline_neutral", "pipeline_human", "pipeline_ankle",
                                                                   "pipeline_resets", "pipeline_heel",
                                                                   "pipeline_nonneutral", "pipeline_paper",
                                                                   "pipeline_cocontraction", "pipeline_vmax",
                                                                   "pipeline_fit", "pipeline_window",
                                                                   "pipeline_effort", "pipeline_window_effort"}


def test_simulating_a_body_preset_or_tuning_config_says_what_it_is(elsewhere, capsys):
    for name, what in (("body/winter_h0918", "body preset"), ("tune_walk", "tuning config")):
        assert main(["simulate", name, "--seconds", "0.05", "--out", "run", "--quiet"]) == 2
        err = capsys.readouterr().err.strip()
        shipped_models = ("paper, tuned, tuned_ankle, tuned_cocontraction, tuned_compass, tuned_effort, tuned_fit, "
                          "tuned_heel, "
                          "tuned_knee, "
                          "tuned_nonneutral, tuned_resets, tuned_stiff, tuned_symmetric, tuned_vmax, "
                          "tuned_window_effort")
        assert len(err.splitlines()) == 1 and what in err and shipped_models in err, err
        assert not (elsewhere / "run").exists()


def test_describe_falls_back_to_the_name(tmp_path):
    (tmp_path / "a.yaml").write_text("\nname: 'plain'\nbody: x\n")
    (tmp_path / "b.yaml").write_text("# " + "long words " * 30 + "\nname: b\n")
    assert shipped.describe(tmp_path / "a.yaml") == "plain"
    d = shipped.describe(tmp_path / "b.yaml", width=40)
    assert len(d) == 40 and d.endswith("...")


def test_simulate_by_name_from_an_empty_directory(elsewhere):
    rc = main(["simulate", "tuned", "--seconds", "0.05", "--out", "run", "--quiet", "--no-plots"])
    assert rc == 0
    s = json.loads((elsewhere / "run" / "summary.json").read_text())
    assert s["config"] == "tuned" and s["config_path"] == "tuned"
    assert s["config_file"] == str((shipped.configs_dir() / "tuned.yaml").resolve())


def test_simulate_unknown_name_exits_2_and_writes_nothing(elsewhere, capsys):
    assert main(["simulate", "tunde", "--seconds", "0.05", "--out", "run", "--quiet"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "tunde" in err and "tuned" in err
    assert not (elsewhere / "run").exists()


# ------------------------------------------------------------------------------------------ packaging
def test_pyproject_lists_every_package_of_the_tree():
    """The packages are listed by hand (for the configs/ mapping): a new subpackage must be added there."""
    tool = tomllib.loads((REPO / "pyproject.toml").read_text())["tool"]["setuptools"]
    listed = set(tool["packages"])
    found = {p.parent.relative_to(REPO).as_posix().replace("/", ".")
             for top in ("cpgwalk", "optimize") for p in (REPO / top).rglob("__init__.py")
             if "__pycache__" not in p.parts}
    assert found | {"cpgwalk.configs", "cpgwalk.configs.body"} == listed  # the data folders configs/, configs/body/
    assert tool["package-dir"] == {"cpgwalk.configs": "configs"}
    assert tool["package-data"]["cpgwalk.configs"] == ["*.yaml", "*.npz"]  # npz: start states beside configs
    assert tool["package-data"]["cpgwalk.configs.body"] == ["*.yaml"]
    assert not (REPO / "cpgwalk" / "configs").exists()  # one copy in git: configs/


def _clean_env() -> dict:
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME", "VIRTUAL_ENV")}
    env["MPLBACKEND"] = "Agg"
    return env


@pytest.mark.slow
def test_wheel_installs_and_runs_from_an_empty_directory(tmp_path):
    """Build the wheel, install it into a fresh venv, run the shipped config and the env from an empty folder.

    The venv sees the system site-packages (no dependency download), but the imported cpgwalk must be the
    wheel's: its ``__file__`` is checked.
    """
    src = tmp_path / "src"  # a clean copy, so no stale build/ folder of the work tree leaks into the wheel
    src.mkdir()
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc", "*.nbi", "*.nbc")
    for name in ("pyproject.toml", "README.md", "LICENSE"):
        shutil.copy2(REPO / name, src / name)
    for name in ("cpgwalk", "optimize", "configs"):
        shutil.copytree(REPO / name, src / name, ignore=ignore)
    dist = tmp_path / "dist"
    env = _clean_env()
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(dist), str(src)],
                   check=True, env=env, cwd=tmp_path, capture_output=True, text=True)
    (wheel,) = dist.glob("cpgwalk-*.whl")
    import zipfile

    with zipfile.ZipFile(wheel) as z:
        members = set(z.namelist())
    for n in shipped.names():
        assert f"cpgwalk/configs/{n}.yaml" in members, n
    assert "cpgwalk/viewer.html" in members
    for p in (REPO / "configs").glob("*.npz"):  # start states beside their configs (scenario.initial_state)
        assert f"cpgwalk/configs/{p.name}" in members, p
    assert any(m.endswith(".dist-info/licenses/LICENSE") for m in members)  # license-files (PEP 639)
    for p in (REPO / "cpgwalk").rglob("*.py"):
        if "__pycache__" not in p.parts:
            assert p.relative_to(REPO).as_posix() in members, p

    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)], check=True, env=env)
    py = venv / "bin" / "python"
    subprocess.run([str(py), "-m", "pip", "install", "-q", "--no-deps", "--no-index", str(wheel)], check=True,
                   env=env, capture_output=True, text=True)
    empty = tmp_path / "empty"
    empty.mkdir()
    site = subprocess.run([str(py), "-c", "import cpgwalk, sysconfig; print(cpgwalk.__file__); "
                                          "print(sysconfig.get_paths()['purelib'])"],
                          check=True, env=env, cwd=empty, capture_output=True, text=True).stdout.split()
    assert Path(site[0]).resolve().is_relative_to(Path(site[1]).resolve()), site
    assert Path(site[1]).resolve().is_relative_to(venv.resolve()), site

    r = subprocess.run([str(py), "-c", "from cpgwalk import load_config; import pathlib; "
                        "p = pathlib.Path(load_config('tuned_compass').scenario.initial_state); "
                        "print(p.is_file(), p.name)"], env=env, cwd=empty, capture_output=True, text=True)
    assert r.stdout.split() == ["True", "tuned_compass_start.npz"], r.stderr  # its start state came along
    r = subprocess.run([str(venv / "bin" / "cpgwalk"), "simulate", "tuned", "--seconds", "2", "--quiet",
                        "--view"], env=env, cwd=empty, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    s = json.loads((empty / "runs" / "tuned-both" / "summary.json").read_text())
    assert s["status"] == "walking" and s["time_walked_s"] == pytest.approx(2.0)
    assert Path(s["config_file"]).is_relative_to(Path(site[1]).resolve())
    assert (empty / "runs" / "tuned-both" / "viewer.html").stat().st_size > 10_000

    code = ("import gymnasium as gym, cpgwalk; env = gym.make('cpgwalk/CPGWalk-v0'); env.reset(seed=0); "
            "print(cpgwalk.__file__); print(env.unwrapped.config.name)")
    r = subprocess.run([str(py), "-c", code], env=env, cwd=empty, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    file, name = r.stdout.split()
    assert Path(file).resolve().is_relative_to(Path(site[1]).resolve()) and name == "tuned"

    r = subprocess.run([str(venv / "bin" / "cpgwalk"), "configs"], env=env, cwd=empty, capture_output=True,
                       text=True)
    assert r.returncode == 0 and "body/winter_h0918" in r.stdout and str(Path(site[1]).resolve()) in r.stdout

    # the plugin subcommands come from the wheel's entry points (cpgwalk.commands), the tuned config's body
    # preset reference resolves inside the installed package
    r = subprocess.run([str(venv / "bin" / "cpgwalk"), "--help"], env=env, cwd=empty, capture_output=True,
                       text=True)
    assert r.returncode == 0 and all(c in r.stdout for c in ("tune", "calibrate-reset", "robustness")), r.stdout
    assert "cpgwalk.commands" in zipfile.ZipFile(wheel).read(
        next(m for m in members if m.endswith("entry_points.txt"))).decode()
