"""optimize.desaturate: the weights that the clip of eq. 3 hides are lowered, by hand on a pulse layout, and the
default of sessions 9-10 (tuned_heel) walks bit for bit the same with them (the drive before the clip falls, the
effort does not)."""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from cpgwalk import Simulator, load_config
from cpgwalk.config import ConfigError, replace
from optimize.desaturate import MARGIN, desaturate, desaturated_weights, phase_segments

ROOT = Path(__file__).resolve().parents[1]
PULSES = {"nervous.pulses.start_rad": (0.0, 1.0, 3.0, 4.0, 6.0), "nervous.pulses.width_rad": (2.0, 0.5, 0.5, 1.0, 1.0)}


def test_phase_segments_follow_the_pulse_edges():
    # pulse 1 [0, 2), pulse 2 [1, 1.5), pulse 3 [3, 3.5), pulse 4 [4, 5), pulse 5 [6, 7 - 2 pi) wraps through 0
    seg = phase_segments(PULSES["nervous.pulses.start_rad"], PULSES["nervous.pulses.width_rad"])
    end5 = 7.0 - 2 * math.pi
    assert seg[0] == (True, False, False, False, True)      # [0, 0.717): pulses 1 and 5
    assert seg[1] == (True, False, False, False, False)     # [0.717, 1)
    assert seg[2] == (True, True, False, False, False)      # [1, 1.5)
    assert len(seg) == 10 and seg[-1] == (False, False, False, False, True)  # [6, 2 pi)
    assert end5 == pytest.approx(0.7168, abs=1e-4)


def test_desaturated_weights_by_hand():
    cfg = load_config("tuned", {**PULSES, "nervous.weights.VA": [1.5, 0.4, 0.9, 1.2, 0.3],
                                "nervous.weights.BFS": [0.6, 0.7, 0.0, 0.0, 0.0]})
    va = desaturated_weights(cfg)["VA"]
    # by hand, largest weight first. w1 = 1.5 covers [0, 2) with sums 1.8 (with w5), 1.5, 1.9 (with w2), 1.5:
    # lowered by 1.5 - 1 - margin to 1 + margin. w4 = 1.2 is alone on [4, 5): to 1 + margin. w3 = 0.9 is alone
    # under 1: unchanged. w2 = 0.4 is on [1, 1.5) only, where the sum is now 1.4 + margin: lowered by 0.4, to 0.
    # w5 = 0.3 is alone on [6, 2 pi), under 1: unchanged.
    assert va[0] == pytest.approx(1.0 + MARGIN, abs=1e-12)
    assert va[3] == pytest.approx(1.0 + MARGIN, abs=1e-12)
    assert va[2] == 0.9 and va[4] == 0.3
    assert va[1] == pytest.approx(0.0, abs=1e-12)
    bfs = desaturated_weights(cfg)["BFS"]  # sums 0.6 and 1.3: w1's pulse has a segment under 1, so it stays
    assert bfs[0] == 0.6 and bfs[1] == pytest.approx(0.4 + MARGIN, abs=1e-12)
    with pytest.raises(ConfigError, match="posture input"):
        desaturated_weights(cfg, muscles=("SO",))


def test_the_heel_gait_walks_bit_for_bit_the_same_with_lower_drive():
    from cpgwalk.measures import mean_drive_sq

    cfg = load_config("tuned_heel", {"integrator.dt_s": 2.5e-4})
    new = desaturate(cfg)
    assert new.nervous.weights["VA"] != cfg.nervous.weights["VA"]  # tuned_heel has hidden weights
    a, b = Simulator(cfg).rollout(3.0), Simulator(new).rollout(3.0)
    assert np.array_equal(a.q, b.q) and np.array_equal(a.act, b.act)
    assert mean_drive_sq(b) < mean_drive_sq(a) - 2.0
    untouched = replace(cfg, **{"nervous.weights.VA": (0.1, 0.1, 0.1, 0.1, 0.1)})
    assert desaturated_weights(untouched)["VA"] == [0.1] * 5


def test_cli_writes_a_config_and_refuses_a_folder(tmp_path):
    out = tmp_path / "d.yaml"
    r = subprocess.run([sys.executable, "-m", "optimize.desaturate", "tuned", "--out", str(out)], cwd=ROOT,
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert load_config(out).nervous.weights["VA"] == desaturate(load_config("tuned")).nervous.weights["VA"]
    assert out.read_text().startswith("# tuned with the weights hidden")
    r = subprocess.run([sys.executable, "-m", "optimize.desaturate", "tuned", "--out", str(tmp_path)], cwd=ROOT,
                       capture_output=True, text=True)
    assert r.returncode == 2 and "is a folder" in r.stderr and len(r.stderr.strip().splitlines()) == 1
    r = subprocess.run([sys.executable, "-m", "optimize.desaturate", "tuned", "--out", str(out / "x.yaml")],
                       cwd=ROOT, capture_output=True, text=True)  # its "folder" is a file
    assert r.returncode == 2 and "does not exist" in r.stderr and len(r.stderr.strip().splitlines()) == 1


def test_pipeline_stage_builds_the_command():
    from optimize.pipeline import stage_command

    cmd, dest = stage_command({"name": "d", "kind": "desaturate", "base": "configs/tuned.yaml"}, Path("out"), None,
                              [], None)
    assert cmd[-4:] == ["optimize.desaturate", "configs/tuned.yaml", "--out", str(Path("out") / "d.yaml")]
    assert dest == Path("out") / "d.yaml"


def test_a_first_desaturate_stage_needs_a_config(tmp_path):
    import yaml

    from optimize.pipeline import load_stages

    p = tmp_path / "stages.yaml"
    p.write_text(yaml.safe_dump({"stages": [{"name": "d", "kind": "desaturate"}]}))
    with pytest.raises(ConfigError, match="first stage needs a config file"):
        load_stages(p)
    p.write_text(yaml.safe_dump({"stages": [{"name": "d", "kind": "desaturate", "base": "x.yaml", "top": 3}]}))
    with pytest.raises(ConfigError, match=r"unknown key.*top.*valid keys for desaturate are base, kind, name"):
        load_stages(p)
