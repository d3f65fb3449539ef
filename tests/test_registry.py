"""The parameter registry (issue 13): one source for the 66 nervous-system parameters (cpgwalk.params)."""

from __future__ import annotations

import dataclasses
import re

import numpy as np
import pytest
import yaml

from cpgwalk.config import MUSCLES, Nervous, Posture, load_config, replace
from cpgwalk.params import NERVOUS_PARAMS, PARAM_BY_NAME, build_params, paper_k_phi, paper_nonzero_weights
from cpgwalk.shipped import path as shipped_path


def test_every_parameter_sits_at_its_kernel_index():
    """Changing one parameter in the config changes exactly its registry kernel index, to that value."""
    cfg = load_config("paper")
    P0 = build_params(cfg)
    seen = set()
    for p in NERVOUS_PARAMS:
        v = p.get(cfg.nervous)
        new = v + 0.0123 if not p.periodic else (v + 0.0123) % (2 * np.pi)
        key = "nervous." + (p.name if p.kind != "K_phi" else "K_phi." + cfg.nervous.phase_reset.mode)
        P = build_params(replace(cfg, **{key: new}))
        diff = np.flatnonzero(P != P0)
        assert diff.tolist() == [p.kernel], p.name
        assert P[p.kernel] == new
        seen.add(p.kernel)
    assert len(seen) == 66


def test_paper_values_are_the_paper_yaml():
    raw = yaml.safe_load(shipped_path("paper").read_text())["nervous"]
    assert paper_k_phi() == {"none": raw["K_phi"]["none"], "off": raw["K_phi"]["off"],
                             "contact": raw["K_phi"]["contact"], "both": raw["K_phi"]["both"]}
    assert PARAM_BY_NAME["weights.SO[1]"].paper == raw["weights"]["SO"][1]
    assert PARAM_BY_NAME["posture.K_com_SO"].paper == raw["posture"]["K_com_SO"]
    assert PARAM_BY_NAME["K_phi"].paper == raw["K_phi"]["both"]
    nz = [f"weights.{m}[{i}]" for m in MUSCLES for i, w in enumerate(raw["weights"][m]) if w > 0]
    assert sorted(paper_nonzero_weights()) == sorted(nz) and len(nz) == 12


def test_units_and_ranges_come_from_the_schema():
    meta = {f.name: f.metadata for f in dataclasses.fields(Nervous)}["K_phi"]
    k = PARAM_BY_NAME["K_phi"]
    assert (k.unit, k.lo, k.hi) == (meta["unit"], meta["lo"], meta["hi"])
    pm = {f.name: f.metadata for f in dataclasses.fields(Posture)}
    for name in ("theta_trunk_ref_rad", "v_com_ref_m_s", "K_trunk_IL", "K_com_SO"):
        p = PARAM_BY_NAME[f"posture.{name}"]
        assert (p.unit, p.lo, p.hi) == (pm[name]["unit"], pm[name]["lo"], pm[name]["hi"])
    assert PARAM_BY_NAME["pulses.width_rad[2]"].lo_open and PARAM_BY_NAME["pulses.start_rad[0]"].periodic


def test_clients_derive_from_the_registry():
    """The tuner's space, the Simulator's posture setters and the experiments' paper K_phi use the registry."""
    from cpgwalk import Simulator
    from cpgwalk.experiments.run import PAPER_MODE_KPHI
    from cpgwalk.sim.simulator import Simulator as S
    from optimize import space

    assert [d.name for d in space.CATALOGUE] == [p.name for p in NERVOUS_PARAMS]
    assert space._LIMITS["K_phi"][:2] == (PARAM_BY_NAME["K_phi"].lo, PARAM_BY_NAME["K_phi"].hi)
    assert space.GROUPS["weights12"] == paper_nonzero_weights()
    assert PAPER_MODE_KPHI == {m: paper_k_phi()[m] for m in ("off", "contact", "both")}
    sim = Simulator.from_config("paper")
    gains = sim.posture_gains()
    assert list(gains) == [p.path[1] for p in NERVOUS_PARAMS if p.path[0] == "posture"]
    assert gains == {p.path[1]: p.paper for p in NERVOUS_PARAMS if p.path[0] == "posture"}
    assert S._POSTURE_INDEX is __import__("cpgwalk.params").params.POSTURE_KERNEL


@pytest.mark.parametrize("name", ["K_phi", "pulses.start_rad[3]", "weights.GC[1]", "phase_reset.phi_off_rad"])
def test_get_reads_the_config(name):
    cfg = load_config("tuned")
    p = PARAM_BY_NAME[name]
    assert p.get(cfg.nervous) == build_params(cfg)[p.kernel]


def test_docstring_tables_match_the_registry():
    """The tuner's parameter table (optimize/space.py) and the env's posture table list the registry's kinds,
    counts and units."""
    from cpgwalk.envs.walk import CPGWalkEnv
    from optimize import space

    lines = space.__doc__.splitlines()
    rules = [i for i, ln in enumerate(lines) if ln.startswith("=====")]
    counts: dict[str, int] = {}
    for line in lines[rules[1] + 1:rules[2]]:  # the table body
        left, n, kind = re.match(r"^(.*?)\s{2,}(\d+)\s+(\S+)", line).groups()
        counts[kind] = counts.get(kind, 0) + int(n)
    want: dict[str, int] = {}
    for p in NERVOUS_PARAMS:
        want[p.kind] = want.get(p.kind, 0) + 1
    assert counts == want
    doc = CPGWalkEnv.__doc__
    rows = [ln for ln in doc.splitlines() if ln.strip().startswith("| ") and "$K^{" in ln or "$D^{" in ln]
    units = [r.split("|")[5].strip() for r in rows]
    assert units == [p.unit for p in NERVOUS_PARAMS if p.kind in ("K_trunk", "D_trunk", "K_com")]
