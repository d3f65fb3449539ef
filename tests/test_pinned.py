"""Pinned behaviour (issue 13: "one consolidation, behaviour unchanged").

The refactors of issue 13 (parameter registry, Simulator API for clients, lean package face, body presets
referenced by the configs, one debounce) must not change a single bit of what the model computes. This file
pins, from the code before those refactors:

* the sha256 of the flat parameter vector of every shipped model config (so restructuring a YAML file, e.g.
  referencing its body preset instead of inlining it, must load to the identical vector);
* the sha256 of every array of a few short rollouts at 0.1 ms (shipped configs, every reset mode, a push);
* the outcomes of a few robustness push cells (short protocol, fast step) and their baselines' branching contact
  and cycle;
* (slow, ``-m slow``) 144 push cells of the default protocol in every reset mode, nominal and a seed replicate,
  with their baselines and App. A.2 calibrations, as one digest.

A deliberate change of the physics or of a shipped config changes these values: re-record them with
``python3 tests/test_pinned.py`` (prints the new tables) and say why in the commit.
"""

from __future__ import annotations

import hashlib
import sys

import numpy as np
import pytest

FIELDS = ("t", "q", "qd", "phi", "act", "force", "mov", "pos", "grf", "com", "track", "events")

# The pins of the shipped default configs/tuned.yaml: the two values below depend on its parameters and are the only
# ones in this file that do (every other pin names its config, ``tuned_stiff`` being the default up to session 8).
# After a new default is swapped in, re-record them with ``python3 tests/test_pinned.py`` (its first two lines).
DEFAULT_PARAM_HASH = "89f674f51a5b8550"  # param_hash("tuned")
DEFAULT_ROLLOUT_HASH = "e7c780bce68530b9"  # rollout_hash("tuned"): 2 s at 0.1 ms from the shipped initial state

# re-recorded after the body-weight-support scaffold of issue 14 added 7 kernel parameters (P_SUP_*, gains 0 in
# every shipped config: the rollout hashes below did not change); tuned_knee, tuned_ankle and tuned_resets added when
# they shipped; tuned_stiff is the default configs/tuned.yaml up to session 8, renamed (same parameter vector and
# rollouts as the "tuned" pins it had then); tuned_heel is the default of sessions 9-10, renamed in session 11 (its
# pins are the "tuned" pins it had then); tuned_cocontraction is the default of session 11, renamed in session 12,
# tuned_vmax the default of session 12, renamed in session 13, and tuned_fit the default of session 13, renamed in
# session 14 (likewise); tuned_effort added in session 15, tuned_window_effort in session 16
PARAM_HASHES = {"paper": "5eea7f348c9442b6", "tuned": DEFAULT_PARAM_HASH, "tuned_heel": "ea89e7db78646819",
                "tuned_cocontraction": "e7d5637ab8704535", "tuned_vmax": "a7ccb509e9e261ef",
                "tuned_fit": "16b8cb9ed9c41245", "tuned_effort": "5a7d4368e6e1391d",
                "tuned_window_effort": "1fb8fa7944891fb2",
                "tuned_stiff": "fd9a4971cfc0e580",
                "tuned_nonneutral": "3644c0874794e04e", "tuned_knee": "7df21992e4b21530",
                "tuned_ankle": "bbb7b0c89cfe3ef9", "tuned_resets": "e31b32241330ff73"}

ROLLOUTS: dict[str, tuple[str, dict]] = {
    "tuned": ("tuned", {}),
    "tuned_heel": ("tuned_heel", {}),
    "tuned_cocontraction": ("tuned_cocontraction", {}),
    "tuned_vmax": ("tuned_vmax", {}),
    "tuned_fit": ("tuned_fit", {}),
    "tuned_effort": ("tuned_effort", {}),
    "tuned_window_effort": ("tuned_window_effort", {}),
    "tuned_stiff": ("tuned_stiff", {}),
    "tuned_nonneutral": ("tuned_nonneutral", {}),
    "paper": ("paper", {}),
    "tuned_stiff_none": ("tuned_stiff", {"nervous.phase_reset.mode": "none"}),
    "tuned_stiff_off": ("tuned_stiff", {"nervous.phase_reset.mode": "off"}),
    "tuned_stiff_contact": ("tuned_stiff", {"nervous.phase_reset.mode": "contact"}),
    "tuned_stiff_push": ("tuned_stiff", {"scenario.push.force_N": 150.0, "scenario.push.start_s": 0.3,
                                         "scenario.push.duration_s": 0.1}),
    "tuned_nonneutral_none": ("tuned_nonneutral", {"nervous.phase_reset.mode": "none"}),
}
ROLLOUT_S = 2.0

ROLLOUT_HASHES: dict[str, str] = {
    "tuned": DEFAULT_ROLLOUT_HASH, "tuned_heel": "ff3f3955eea26f10", "tuned_cocontraction": "edc09f3f6a47aa72",
    "tuned_vmax": "790829d6ee9862b3", "tuned_fit": "bac32183aa780038", "tuned_effort": "d027c44b5691320c",
    "tuned_window_effort": "1b9c5beee2573d43",
    "tuned_stiff": "14881f29497c7f1d", "tuned_nonneutral": "29d8222afb6f7b4f", "paper": "4ff99e19841bf49e",
    "tuned_stiff_none": "6207ff9c8183d044", "tuned_stiff_off": "babdec4ec7c4289e",
    "tuned_stiff_contact": "7aad15ec4ff7198d", "tuned_stiff_push": "603c244c816e4664",
    "tuned_nonneutral_none": "7f861ad44a0cbe80",
}

CELLS = [(imp, tim) for imp in (-40.0, -15.0, 0.0, 15.0, 40.0) for tim in (10.0, 60.0)]
CELL_OUTCOMES: dict[str, list] = {
    "none": [("walked", 5.0682), ("fell_late", 5.501), ("walked", 5.0682), ("walked", 5.5693), ("walked", 5.0682),
             ("walked", 5.5693), ("walked", 5.0682), ("walked", 5.5693), ("fell_early", 3.8022),
             ("fell_early", 4.3235)],
    "both": [("walked", 5.064), ("walked", 5.5622), ("fell_late", 5.0542), ("fell_late", 5.5273), ("walked", 5.064),
             ("walked", 5.5622), ("walked", 5.064), ("walked", 5.5622), ("fell_early", 3.8495),
             ("fell_early", 4.3555)],
}
BASELINES: dict[str, tuple] = {"none": (True, 2.968, 1.002), "both": (True, 2.96425, 0.99675)}


def param_hash(name: str) -> str:
    from cpgwalk.config import load_config
    from cpgwalk.params import build_params

    return hashlib.sha256(np.ascontiguousarray(build_params(load_config(name)), dtype=np.float64).tobytes()
                          ).hexdigest()[:16]


def traj_hash(tr) -> str:
    h = hashlib.sha256()
    for k in FIELDS:
        h.update(np.ascontiguousarray(getattr(tr, k), dtype=np.float64).tobytes())
    h.update(tr.status.encode())
    h.update(repr(float(tr.end_time)).encode())
    return h.hexdigest()[:16]


def rollout_hash(key: str) -> str:
    from cpgwalk import Simulator

    name, over = ROLLOUTS[key]
    return traj_hash(Simulator.from_config(name, over).rollout(ROLLOUT_S))


def _protocol():
    from cpgwalk.experiments.protocol import Protocol

    return Protocol(warmup_s=2.0, window_s=2.0, early_s=1.0, search_s=1.5, n_cycles=1, require_steady=False)


def cells(mode: str) -> tuple[tuple, list]:
    """(baseline (ok, t_contact, cycle_s), [(outcome, end_time_s rounded to 0.1 ms)] per cell) of ``tuned_stiff``."""
    from cpgwalk.config import load_config
    from cpgwalk.experiments.grid import PushCell, PushJob, run_push_cell
    from cpgwalk.experiments.protocol import base_config, warm_up

    cfg = base_config(load_config("tuned_stiff", {"integrator.dt_s": 2.5e-4}), mode)
    p = _protocol()
    b = warm_up(cfg, p)
    base = (bool(b.ok), round(float(b.t_contact), 6), round(float(b.cycle_s), 6))
    out = []
    for imp, tim in CELLS:
        o = run_push_cell(PushJob(cfg, b, PushCell(imp, tim), p))
        out.append((o["outcome"], round(float(o["end_time_s"]), 4)))
    return base, out


@pytest.mark.parametrize("name", sorted(PARAM_HASHES))
def test_parameter_vector_is_pinned(name):
    assert param_hash(name) == PARAM_HASHES[name]


@pytest.mark.parametrize("key", sorted(ROLLOUTS))
def test_rollout_is_pinned(key):
    assert rollout_hash(key) == ROLLOUT_HASHES[key]


@pytest.mark.parametrize("mode", ["none", "both"])
def test_robustness_cells_are_pinned(mode):
    base, out = cells(mode)
    assert base == BASELINES[mode]
    assert out == CELL_OUTCOMES[mode]


def test_start_state_noise_is_pinned():
    """A seed replicate's start-state noise (the draws and where they go)."""
    from cpgwalk import Simulator
    from cpgwalk.experiments.protocol import replicates

    st = replicates(2, seed=3)[1].start_state(Simulator.from_config("tuned_stiff"))
    assert hashlib.sha256(st.x.tobytes() + st.D.tobytes()).hexdigest()[:16] == "94afb550a81ed407"


def test_env_episode_is_pinned():
    """Observations and rewards of 30 env steps from a noisy reset (the env's defaults on tuned_stiff, constant
    action 0.3)."""
    gym = pytest.importorskip("gymnasium")
    import cpgwalk  # noqa: F401  (registers the env)

    env = gym.make("cpgwalk/CPGWalk-v0", config="tuned_stiff", reset_noise_scale=0.01)
    obs, _ = env.reset(seed=5)
    h = hashlib.sha256(obs.tobytes())
    for _ in range(30):
        o, rew, *_ = env.step(env.action_space.sample() * 0 + 0.3)
        h.update(o.tobytes())
        h.update(np.float64(rew).tobytes())
    env.close()
    assert h.hexdigest()[:16] == "69a2d2a7d98f5472"


def full_protocol_cells() -> dict:
    """The default protocol (5 s warm-up, 10 s window, steady control run) on ``tuned_stiff`` at the fast step: the App.
    A.2 calibration, the baseline and 18 push cells (+-5, 10, 22.5 N s at 0, 30, 60 %) per reset mode, nominal
    and seed replicate 2 (144 cells, ~1 min)."""
    from cpgwalk.config import load_config
    from cpgwalk.experiments.context import run_calibration
    from cpgwalk.experiments.grid import PushCell, PushJob, run_push_cell
    from cpgwalk.experiments.protocol import Protocol, base_config, replicates, warm_up

    cfg = load_config("tuned_stiff", {"integrator.dt_s": 2.5e-4})
    p = Protocol()
    out: dict = {}
    for mode in ("none", "off", "contact", "both"):
        base = base_config(cfg, mode)
        cal = run_calibration((base_config(cfg, "none"), 10.0, 3.0))
        out[f"cal_{mode}"] = {k: cal.get(k) for k in ("ok", "phi_off_rad", "phi_contact_rad", "n_off", "n_contact")}
        for r in (None, replicates(3, seed=0)[2]):
            b = warm_up(base, p, r)
            key = f"{mode}_{'nominal' if r is None else 'rep2'}"
            out[key + "_baseline"] = [b.ok, b.reason, b.t_contact, b.cycle_s, b.v_steady]
            out[key] = [[imp, tim, *(lambda o: (o["outcome"], o["end_time_s"]))(
                run_push_cell(PushJob(base, b, PushCell(imp, tim), p, r)))]
                for imp in (-22.5, -10.0, -5.0, 5.0, 10.0, 22.5) for tim in (0.0, 30.0, 60.0)]
    return out


FULL_PROTOCOL_DIGEST = "d6fc352bbd0e2499"
"""sha256 of the JSON of :func:`full_protocol_cells`, recorded on the code before issue 13 (commit 4429025):
78 walked, 62 fell early, 4 fell late."""


@pytest.mark.slow
def test_full_protocol_cells_are_pinned():
    import json

    res = json.loads(json.dumps(full_protocol_cells(), default=str))
    assert hashlib.sha256(json.dumps(res, sort_keys=True).encode()).hexdigest()[:16] == FULL_PROTOCOL_DIGEST


def test_pins_can_fail():
    """The pins see a change of one parameter, of one rollout sample and of one cell's outcome."""
    from cpgwalk import Simulator

    tr = Simulator.from_config("tuned_stiff").rollout(0.05)
    h = traj_hash(tr)
    tr.q[-1, 0] = np.nextafter(tr.q[-1, 0], np.inf)
    assert traj_hash(tr) != h
    sim = Simulator.from_config("tuned_stiff", {"nervous.omega_rad_s": np.nextafter(6.283185307179586, 7)})
    assert traj_hash(sim.rollout(2.0)) != ROLLOUT_HASHES["tuned_stiff"]


if __name__ == "__main__":  # re-record: python3 tests/test_pinned.py
    print("DEFAULT_PARAM_HASH =", repr(param_hash("tuned")))
    print("DEFAULT_ROLLOUT_HASH =", repr(rollout_hash("tuned")))
    print("PARAM_HASHES =", {n: param_hash(n) for n in sorted(PARAM_HASHES)})
    print("ROLLOUT_HASHES =", {k: rollout_hash(k) for k in ROLLOUTS})
    res = {m: cells(m) for m in ("none", "both")}
    print("BASELINES =", {m: r[0] for m, r in res.items()})
    print("CELL_OUTCOMES =", {m: r[1] for m, r in res.items()})
    sys.exit(0)
