"""Provenance (issue 13): shipped configs reference their body preset; commands are recorded as typed."""

from __future__ import annotations

import hashlib
import subprocess
import sys
from pathlib import Path

import numpy as np
import yaml

from cpgwalk.config import dump_config, load_config, replace, shipped_body_reference, to_dict
from cpgwalk.params import build_params

REPO = Path(__file__).resolve().parents[1]


def test_shipped_model_configs_reference_their_body_preset():
    """A shipped model config names its body preset instead of inlining a copy that could fork from it."""
    for name in ("tuned", "tuned_effort", "tuned_window_effort", "tuned_fit", "tuned_vmax", "tuned_cocontraction",
                 "tuned_heel", "tuned_stiff", "tuned_nonneutral", "tuned_knee", "tuned_ankle", "tuned_resets", "paper"):
        raw = yaml.safe_load((REPO / "configs" / f"{name}.yaml").read_text())
        derived = ("tuned", "tuned_effort", "tuned_window_effort", "tuned_fit",
                   "tuned_vmax")  # on the faster-plantarflexor preset
        want = "body/winter_h0918_vmax20.yaml" if name in derived else "body/winter_h0918.yaml"
        assert raw["body"] == want, name
        assert shipped_body_reference(load_config(name)) == raw["body"]


def test_dump_with_a_body_reference_loads_to_the_same_config(tmp_path):
    cfg = load_config("tuned")
    dump_config(cfg, tmp_path / "a.yaml", "x", reference_body=True)
    assert yaml.safe_load((tmp_path / "a.yaml").read_text())["body"] == "body/winter_h0918_vmax20.yaml"
    back = load_config(tmp_path / "a.yaml")  # found among the shipped presets (not next to the file)
    assert to_dict(back) == to_dict(cfg)
    assert hashlib.sha256(build_params(back).tobytes()).digest() == hashlib.sha256(build_params(cfg).tobytes()).digest()
    forked = replace(cfg, **{"body.segments.hat.mass_kg": 51.0})
    dump_config(forked, tmp_path / "b.yaml", reference_body=True)  # not the preset any more: inlined
    assert isinstance(yaml.safe_load((tmp_path / "b.yaml").read_text())["body"], dict)
    assert np.array_equal(build_params(load_config(tmp_path / "b.yaml")), build_params(forked))


def test_finalize_records_its_command_as_typed(tmp_path):
    run = REPO / "docs" / "tuning" / "pipeline_neutral" / "neutral"  # the run that made tuned_stiff
    out = tmp_path / "final.yaml"
    cmd = [sys.executable, "-m", "optimize.finalize", str(run), "--out", str(out), "--config",
           "configs/tuned_stiff.yaml", "--set", "nervous.phase_reset.mode=both"]
    subprocess.run(cmd, check=True, capture_output=True, cwd=REPO)
    text = out.read_text()
    assert ("# then: python -m optimize.finalize " + " ".join(cmd[3:])) in text
    assert yaml.safe_load(text)["body"] == "body/winter_h0918.yaml"
