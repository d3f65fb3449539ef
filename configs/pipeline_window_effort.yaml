# Session 16: the default's co-contraction lowered while its reset-phase window is kept (a probe of issue 14;
# not a link of configs/pipeline_paper.yaml). Run by
#   python -m optimize.pipeline configs/pipeline_window_effort.yaml --out runs/pipeline_window_effort --workers 2
# Why: session 15's homotopy (configs/pipeline_effort.yaml) lowered the default's effort by 13 % (4.29 -> 3.72),
# but the late edge of its reset-phase window fell from +0.023 to +0.003 rad (docs/gait_effort/reset_window.txt),
# and with contact or both resets it lost most of its push robustness (docs/robustness_effort/). The same stage
# here, with one more condition on every step: it must also walk the 20 s in mode both with both calibrated reset
# phases shifted by -0.02 and +0.015 rad (optimize.cocontraction --phase-offsets; inside the default's window,
# -0.037 .. +0.023 rad). Push robustness stays out of the check.
# Decided before the run (issue 14's "compared fairly"): the result becomes the default only if it (1) passes the
# 60 s check at 0.1 ms in all four modes (the stage's final check), (2) lowers the effort by at least 0.3, (3) keeps
# every joint's RMS within 0.01 rad of the default's, and (4) its own fidelity study keeps a fast step of 0.25 ms;
# its robustness suite is then run and reported whatever it shows, and does not decide. Offsets are our choice.
stages:
  - name: lower
    kind: cocontraction
    base: configs/tuned.yaml
    speed: [1.3, 1.5]
    rms_slack: 0.01
    modes: [both, none, "off", contact]
    phase_offsets: [-0.02, 0.015]
  - name: finalize
    kind: finalize
    out: runs/pipeline_window_effort/tuned_window_effort.yaml
    set: {nervous.phase_reset.mode: both, name: tuned_window_effort}
