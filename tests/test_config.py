"""The strict config loader: the shipped paper config against the paper text, and rejection of bad input.

Every expected number below was typed in from the paper (Aoi et al. 2010, Sect. 2 and Appendix A).
"""

from __future__ import annotations

import copy
import math
import os
from pathlib import Path

import numpy as np
import pytest
import yaml

from cpgwalk import ConfigError, Simulator, load_config
from cpgwalk.config import MUSCLES, config_from_dict, dump_config, read_body_preset, read_yaml, resolve_dict, to_dict
from cpgwalk.core import layout as L
from cpgwalk.params import build_params, total_mass

CONFIGS = Path(__file__).resolve().parents[1] / "configs"
PAPER = CONFIGS / "paper.yaml"
BODIES = sorted((CONFIGS / "body").glob("*.yaml"))

# ------------------------------------------------------------------ Appendix A, typed from the paper text
K_PHI = 1.7  # A.1, resets at both foot off and foot contact
STARTS = [6.10, 1.45, 2.53, 3.48, 5.35]
WIDTHS = [0.70, 0.90, 0.90, 1.07, 0.96]
NONZERO_W = {
    ("VA", 1): 0.42, ("TA", 1): 0.56, ("SO", 2): 1.26, ("GC", 2): 0.87, ("IL", 3): 1.04, ("BFS", 3): 1.09,
    ("RF", 3): 0.20, ("VA", 4): 0.17, ("TA", 4): 0.21, ("GM", 5): 0.61, ("BFS", 5): 0.20, ("BFL", 5): 0.20,
}
PHI_OFF, PHI_CONTACT = 3.55, 0.31  # A.2
POSTURE = {"theta_trunk_ref_rad": -0.012, "v_com_ref_m_s": 1.4, "K_trunk_IL": -1.0, "K_trunk_GM": 2.0,
           "D_trunk_IL": -0.2, "D_trunk_GM": 0.4, "K_com_TA": -0.4, "K_com_SO": 0.12}  # A.3


def test_paper_config_has_all_66_nervous_parameters_with_appendix_A_values():
    cfg = load_config(PAPER)
    nv = cfg.nervous
    values = []  # collect all 66 in the order of Sect. 2.4: 1 + 5 + 5 + 45 + 2 + 8
    assert nv.k_phi == K_PHI  # mode both; App. A.1 per mode (none: our choice, the value of both)
    assert nv.k_phi_table() == {"none": 1.7, "off": 4.0, "contact": 2.0, "both": 1.7}
    values.append(nv.k_phi)
    assert list(nv.pulses.start_rad) == STARTS
    assert list(nv.pulses.width_rad) == WIDTHS
    values += list(nv.pulses.start_rad) + list(nv.pulses.width_rad)
    assert list(nv.weights) == list(MUSCLES)
    n_zero = 0
    for m in MUSCLES:
        row = nv.weights[m]
        assert len(row) == 5
        for i, w in enumerate(row):
            values.append(w)
            if (m, i + 1) in NONZERO_W:
                assert w == NONZERO_W[(m, i + 1)], (m, i + 1)
            else:
                assert w == 0.0, (m, i + 1)
                n_zero += 1
    assert n_zero == 33 and len(NONZERO_W) == 12
    assert nv.phase_reset.phi_off_rad == PHI_OFF
    assert nv.phase_reset.phi_contact_rad == PHI_CONTACT
    values += [nv.phase_reset.phi_off_rad, nv.phase_reset.phi_contact_rad]
    for k, v in POSTURE.items():
        assert getattr(nv.posture, k) == v, k
        values.append(getattr(nv.posture, k))
    assert len(values) == 66
    # the other paper constants of Sect. 2
    assert nv.omega_rad_s == pytest.approx(2 * math.pi, rel=1e-15)  # eq. 4
    assert nv.phase_reset.tau_tactile_s == 0.05  # Sect. 2.3.2
    assert nv.posture.delay_s == 0.08  # Sect. 2.3.3
    assert nv.phase_reset.mode == "both"
    assert cfg.integrator.method == "rk4" and cfg.integrator.dt_s == 1e-4  # Sect. 2.1
    assert cfg.body.muscles.rho_rad_s == 30.0  # eq. 2


def test_paper_nervous_parameters_reach_the_parameter_vector():
    cfg = load_config(PAPER)
    P = build_params(cfg)
    assert P[L.P_KPHI] == K_PHI
    assert list(P[L.P_PSTART:L.P_PSTART + 5]) == STARTS
    assert list(P[L.P_PWIDTH:L.P_PWIDTH + 5]) == WIDTHS
    W = P[L.P_W:L.P_W + 45].reshape(9, 5)
    for mi, m in enumerate(MUSCLES):
        for i in range(5):
            assert W[mi, i] == NONZERO_W.get((m, i + 1), 0.0), (m, i + 1)
    assert (P[L.P_PHI_OFF], P[L.P_PHI_CONTACT]) == (PHI_OFF, PHI_CONTACT)
    assert (P[L.P_RESET_OFF], P[L.P_RESET_CONTACT]) == (1.0, 1.0)
    assert P[L.P_N_TAC] == 500 and P[L.P_N_POS] == 800  # 50 ms and 80 ms at 0.1 ms
    got = {"theta_trunk_ref_rad": P[L.P_THETA_REF], "v_com_ref_m_s": P[L.P_V_REF], "K_trunk_IL": P[L.P_K_TR_IL],
           "K_trunk_GM": P[L.P_K_TR_GM], "D_trunk_IL": P[L.P_D_TR_IL], "D_trunk_GM": P[L.P_D_TR_GM],
           "K_com_TA": P[L.P_K_COM_TA], "K_com_SO": P[L.P_K_COM_SO]}
    assert got == POSTURE
    sim = Simulator(cfg)
    assert sim.posture_gains() == POSTURE
    np.testing.assert_array_equal(sim.weights, W)


@pytest.mark.parametrize("mode,flags", [("none", (0.0, 0.0)), ("off", (1.0, 0.0)), ("contact", (0.0, 1.0)),
                                        ("both", (1.0, 1.0))])
def test_phase_reset_modes_map_to_flags(mode, flags):
    P = build_params(load_config(PAPER, {"nervous.phase_reset.mode": mode}))
    assert (P[L.P_RESET_OFF], P[L.P_RESET_CONTACT]) == flags


@pytest.mark.parametrize("body", BODIES, ids=[b.stem for b in BODIES])
def test_body_presets_load_when_referenced_and_keep_the_paper_joint_and_contact_values(body):
    data = read_yaml(PAPER)
    data["body"] = f"body/{body.name}"
    cfg = load_config(data, base_dir=CONFIGS)
    raw = read_body_preset(body)  # a derived preset (``base:``) resolved
    assert cfg.body.preset == raw["preset"] == body.stem
    assert cfg.body.segments.hat.mass_kg == raw["segments"]["hat"]["mass_kg"]
    assert cfg.body.muscles.GC.f_max_N == raw["muscles"]["GC"]["f_max_N"]
    # total mass by hand: Winter and gait2d 50.85 + 2 (7.5 + 3.4875 + 1.0875) = 75.0 kg,
    # Song & Geyer 53.5 + 2 (8.5 + 3.5 + 1.25) = 80.0 kg
    assert total_mass(cfg) == pytest.approx({"winter_h0918": 75.0, "winter_h0918_vmax20": 75.0,
                                             "gait2d": 75.0, "song_geyer": 80.0}[body.stem])
    # Sect. 2.1 / 2.2 values, identical in every preset
    j = cfg.body.joints
    assert (j.viscosity_Nms_per_rad.hip, j.viscosity_Nms_per_rad.knee, j.viscosity_Nms_per_rad.ankle) == \
        (1.09, 3.17, 0.943)
    assert j.knee_range_rad == (-2.8, -0.1) and j.ankle_range_rad == (-1.0, 0.54)
    assert (j.knee_limit_stiffness_Nm_per_rad, j.knee_limit_damping_Nms_per_rad) == (2.0e3, 3.0e2)
    assert (j.ankle_limit_stiffness_Nm_per_rad, j.ankle_limit_damping_Nms_per_rad) == (2.0e2, 30.0)
    assert (j.neutral_rad.hip, j.neutral_rad.knee, j.neutral_rad.ankle) == (0.0, -0.52, 0.0)
    c = cfg.body.contact
    assert (c.k_vertical_N_per_m, c.c_vertical_Ns_per_m) == (2.5e4, 5.0e2)
    assert (c.k_horizontal_N_per_m, c.c_horizontal_Ns_per_m) == (5.0e3, 1.0e2)
    # "4.0 cm inside from the toe and from the heel"
    assert c.heel_inner_m[0] - c.heel_m[0] == pytest.approx(0.04)
    assert c.toe_m[0] - c.toe_inner_m[0] == pytest.approx(0.04)
    sim = Simulator(cfg)
    assert sim.P[L.P_M_HAT] == cfg.body.segments.hat.mass_kg


# ---------------------------------------------------------------------------------------- bad input
def _base() -> dict:
    return resolve_dict(PAPER)


def _err(mutate) -> str:
    d = _base()
    mutate(d)
    with pytest.raises(ConfigError) as ei:
        config_from_dict(d)
    return str(ei.value)


def test_unknown_key_lists_the_valid_keys():
    msg = _err(lambda d: d["nervous"].__setitem__("K_phii", 1.7))
    assert "K_phii" in msg and "nervous" in msg
    for valid in ("omega_rad_s", "K_phi", "pulses", "weights", "phase_reset", "posture"):
        assert valid in msg
    msg = _err(lambda d: d["nervous"]["phase_reset"].__setitem__("tau_tactile", 0.05))
    assert "nervous.phase_reset" in msg and "tau_tactile" in msg
    for valid in ("mode", "phi_off_rad", "phi_contact_rad", "tau_tactile_s"):
        assert valid in msg


def test_unknown_override_key_lists_the_valid_keys():
    """The same mistake through the override API (Simulator.from_config(..., overrides=...), the CLI)."""
    with pytest.raises(ConfigError) as ei:
        load_config(PAPER, {"nervous.K_phii": 1.7})
    msg = str(ei.value)
    assert "K_phii" in msg
    for valid in ("omega_rad_s", "K_phi", "pulses", "weights", "phase_reset", "posture"):
        assert valid in msg, msg


@pytest.mark.parametrize("dotted,value", [("scenario.push.force_N", 10.0), ("scenario.fall.pitch_rad", 0.5)])
def test_override_into_a_section_left_at_its_defaults(dotted, value):
    """scenario.push / scenario.fall have defaults and may be omitted from a file; overriding one of their
    keys is still a valid override."""
    data = _base()
    section = dotted.split(".")[1]
    del data["scenario"][section]
    cfg = load_config(copy.deepcopy(data))  # loads with the defaults
    assert getattr(cfg.scenario, section) is not None
    cfg = load_config(data, {dotted: value})
    assert getattr(getattr(cfg.scenario, section), dotted.split(".")[2]) == value


@pytest.mark.parametrize("value", ["fast", True, [1.7], None])
def test_wrong_type_names_key_and_value(value):
    msg = _err(lambda d: d["nervous"].__setitem__("K_phi", value))
    assert msg.startswith("nervous.K_phi = ")
    assert repr(value) in msg
    assert "number" in msg


@pytest.mark.parametrize("value", [-0.1, -1e-9, float("-inf")])
def test_negative_weight_is_rejected_with_its_range(value):
    msg = _err(lambda d: d["nervous"]["weights"]["IL"].__setitem__(2, value))
    assert "nervous.weights.IL[2]" in msg and repr(value) in msg
    assert "[0, inf)" in msg


def test_nan_weight_is_rejected_with_its_range():
    msg = _err(lambda d: d["nervous"]["weights"]["TA"].__setitem__(0, float("nan")))
    assert "nervous.weights.TA[0]" in msg and "nan" in msg
    assert "[0, inf)" in msg, msg  # the allowed range of w_mi, not "[-inf, inf]"


@pytest.mark.parametrize("value", [0.0, -0.5, 2 * math.pi, 7.0])
def test_pulse_width_outside_open_interval_is_rejected(value):
    msg = _err(lambda d: d["nervous"]["pulses"]["width_rad"].__setitem__(1, value))
    assert "nervous.pulses.width_rad[1]" in msg and repr(value) in msg
    assert "(0, 2 pi)" in msg


@pytest.mark.parametrize("value", [-1.0, 2 * math.pi, 6.5])
def test_pulse_start_outside_one_cycle_is_rejected(value):
    msg = _err(lambda d: d["nervous"]["pulses"]["start_rad"].__setitem__(0, value))
    assert "nervous.pulses.start_rad[0]" in msg and repr(value) in msg and "[0, 2 pi)" in msg


@pytest.mark.parametrize("section,key", [("phase_reset", "tau_tactile_s"), ("posture", "delay_s"),
                                         ("phase_reset", "min_swing_s"), ("phase_reset", "min_stance_s")])
def test_negative_delay_is_rejected(section, key):
    msg = _err(lambda d: d["nervous"][section].__setitem__(key, -0.01))
    assert f"nervous.{section}.{key}" in msg and "-0.01" in msg
    assert "[0, 1]" in msg and " s" in msg


@pytest.mark.parametrize("dt,key,val", [(3e-4, "nervous.phase_reset.tau_tactile_s", "0.05"),
                                        (0.05 / 6, "nervous.posture.delay_s", "0.08"),
                                        (4e-4, "integrator.record_dt_s", "0.001")])
def test_dt_that_does_not_divide_the_delays_is_rejected(dt, key, val):
    msg = _err(lambda d: d["integrator"].__setitem__("dt_s", dt))
    assert msg.startswith(f"{key} = {val}")
    assert "whole number of integration steps" in msg and repr(dt) in msg


def test_posture_delay_not_a_whole_number_of_steps_is_rejected():
    msg = _err(lambda d: d["nervous"]["posture"].__setitem__("delay_s", 0.08005))
    assert msg.startswith("nervous.posture.delay_s = 0.08005") and "integrator.dt_s = 0.0001" in msg


def test_dt_dividing_all_delays_is_accepted():
    cfg = load_config(PAPER, {"integrator.dt_s": 5e-4})
    assert build_params(cfg)[L.P_N_TAC] == 100 and build_params(cfg)[L.P_N_POS] == 160


def test_unknown_phase_reset_mode_is_rejected_with_the_choices():
    msg = _err(lambda d: d["nervous"]["phase_reset"].__setitem__("mode", "sometimes"))
    assert "nervous.phase_reset.mode" in msg and "'sometimes'" in msg
    for choice in ("none", "off", "contact", "both"):
        assert choice in msg


@pytest.mark.parametrize("value", [float("inf"), float("-inf"), float("nan")])
def test_non_finite_posture_gain_is_rejected(value):
    """An infinite or NaN gain would turn every standing-leg command into inf/NaN (eq. 8)."""
    msg = _err(lambda d: d["nervous"]["posture"].__setitem__("K_trunk_GM", value))
    assert "nervous.posture.K_trunk_GM" in msg


def test_nothing_is_written_when_loading_fails(tmp_path, monkeypatch):
    bad = _base()
    bad["nervous"]["phase_reset"]["mode"] = "sometimes"
    path = tmp_path / "bad.yaml"
    text = yaml.safe_dump(bad, sort_keys=False)
    path.write_text(text)
    monkeypatch.chdir(tmp_path)
    before = sorted(os.listdir(tmp_path))
    with pytest.raises(ConfigError):
        load_config(path)
    with pytest.raises(ConfigError):
        Simulator.from_config(path)
    with pytest.raises(ConfigError):
        Simulator.from_config(PAPER, overrides={"nervous.phase_reset.mode": "sometimes"})
    assert sorted(os.listdir(tmp_path)) == before
    assert path.read_text() == text


def test_dump_config_failure_leaves_no_partial_file(tmp_path, monkeypatch):
    import cpgwalk.config as config_mod

    cfg = load_config(PAPER)
    target = tmp_path / "resolved.yaml"
    target.write_text("old contents\n")

    def boom(fd):
        raise OSError("disk full")

    monkeypatch.setattr(config_mod.os, "fsync", boom)
    with pytest.raises(OSError):
        dump_config(cfg, target)
    assert target.read_text() == "old contents\n"
    assert sorted(os.listdir(tmp_path)) == ["resolved.yaml"]


@pytest.mark.parametrize("body", BODIES, ids=[b.stem for b in BODIES])
def test_dump_then_load_round_trip(tmp_path, body):
    data = read_yaml(PAPER)
    data["body"] = str(body)
    cfg = load_config(data, base_dir=CONFIGS)
    out = tmp_path / "sub" / "cfg.yaml"
    dump_config(cfg, out, header="round trip\ntest")
    assert out.read_text().startswith("# round trip\n# test\n")
    again = load_config(out)
    assert again == cfg
    assert to_dict(again) == to_dict(cfg)
    np.testing.assert_array_equal(build_params(again), build_params(cfg))
    # and a second dump is byte-identical
    out2 = tmp_path / "cfg2.yaml"
    dump_config(again, out2, header="round trip\ntest")
    assert out2.read_text() == out.read_text()


def test_overrides_do_not_modify_the_source_mapping():
    data = _base()
    snapshot = copy.deepcopy(data)
    cfg = load_config(data, {"nervous.K_phi": 2.0})
    assert cfg.nervous.K_phi == 2.0
    assert data == snapshot


# ------------------------------------------------------------------ derived body presets (``base:`` + ``set:``)
def _derived(tmp_path: Path, text: str) -> Path:
    (tmp_path / "body").mkdir(exist_ok=True)
    p = tmp_path / "body" / "mine.yaml"
    p.write_text(text)
    return p


def test_the_shipped_derived_preset_is_its_base_but_for_the_two_values_it_sets():
    base = to_dict(load_config(PAPER).body)
    fast = to_dict(load_config(PAPER, {"body": str(CONFIGS / "body" / "winter_h0918_vmax20.yaml")}).body)
    changed = {(g, m, k) for g in ("muscles",) for m in MUSCLES for k in base[g][m] if base[g][m][k] != fast[g][m][k]}
    assert changed == {("muscles", "SO", "v_max_lopt_per_s"), ("muscles", "GC", "v_max_lopt_per_s")}
    assert (fast["muscles"]["SO"]["v_max_lopt_per_s"], base["muscles"]["SO"]["v_max_lopt_per_s"]) == (20.0, 10.0)
    # everything else is the base's; only the labels say what changed
    for d in (base, fast):
        d["muscles"]["SO"].pop("v_max_lopt_per_s"), d["muscles"]["GC"].pop("v_max_lopt_per_s")
        d.pop("preset"), d.pop("source"), d["muscles"].pop("source")
    assert fast == base
    assert "20 l_opt/s" in load_config(PAPER, {"body": "body/winter_h0918_vmax20"}).body.muscles.source


def test_a_derived_preset_chains_and_names_its_file_on_every_error(tmp_path):
    base = CONFIGS / "body" / "winter_h0918.yaml"
    head = f"preset: mine\nsource: test\nbase: {base}\n"
    p = _derived(tmp_path, head + "set: {muscles.TA.f_max_N: 1.0}\n")
    assert read_body_preset(p)["muscles"]["TA"]["f_max_N"] == 1.0
    # a derived preset on a derived preset: both sets apply, the later wins
    q = tmp_path / "body" / "two.yaml"
    q.write_text("preset: two\nsource: t2\nbase: mine.yaml\nset: {muscles.TA.f_max_N: 2.0, gravity_m_s2: 9.0}\n")
    two = read_body_preset(q)
    assert (two["muscles"]["TA"]["f_max_N"], two["gravity_m_s2"], two["preset"]) == (2.0, 9.0, "two")
    for text, words in (
            (head + "set: {muscles.XX.f_max_N: 1.0}\n", ("mine.yaml", "XX")),
            (head + "set: {}\n", ("mine.yaml", "set")),
            (head + "set: {source: x}\n", ("mine.yaml", "top-level")),
            (head + "set: {muscles.TA.f_max_N: 1.0}\nsegments: {}\n", ("mine.yaml", "segments")),
            ("preset: mine\nsource: test\nbase: nobody.yaml\nset: {gravity_m_s2: 9.0}\n", ("nobody.yaml", "mine.yaml")),
            ("preset: mine\nsource: test\nbase: mine.yaml\nset: {gravity_m_s2: 9.0}\n", ("cycle", "mine.yaml")),
            ("preset: mine\nbase: x.yaml\nset: {gravity_m_s2: 9.0}\n", ("mine.yaml", "source"))):
        p = _derived(tmp_path, text)
        with pytest.raises(ConfigError) as e:
            load_config(PAPER, {"body": str(p)})
        msg = str(e.value)
        assert "\n" not in msg and all(w in msg for w in words), (text, msg)
    # a wrong value type is caught by the strict schema, as in any preset
    p = _derived(tmp_path, head + "set: {muscles.TA.f_max_N: lots}\n")
    with pytest.raises(ConfigError, match="f_max_N"):
        load_config(PAPER, {"body": str(p)})


def test_a_config_on_the_derived_preset_dumps_a_reference_to_it(tmp_path):
    cfg = load_config(PAPER, {"body": "body/winter_h0918_vmax20"})
    dump_config(cfg, tmp_path / "c.yaml", reference_body=True)
    assert "body: body/winter_h0918_vmax20.yaml" in (tmp_path / "c.yaml").read_text()
    assert load_config(tmp_path / "c.yaml") == cfg
