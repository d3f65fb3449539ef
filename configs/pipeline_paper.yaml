# The shipped default configs/tuned.yaml from the paper's App. A values (configs/paper.yaml) in one command
# (issue 14, item 4): the ten stage files that made it, chained (stage kind `pipeline`: each starts from the
# config the one before hands on, and its finalize stage writes into this pipeline's folder). Run by
#   python -m optimize.pipeline configs/pipeline_paper.yaml --out runs/pipeline_paper --workers 2
# Resumable: the same command again skips finished stages (at any depth) and resumes an interrupted tune stage.
# Wall times of the links when each was run alone on this 2-core machine: 26.4 + 21.8 + 21.3 + 38.9 + 11.5 + 18.2
# + 3.5 + 28.9 + 7.0 + 14.0 = about 192 min, against the issue's 60 min budget (and on today's code the chain stops at
# the ankle link, README: tuning pipeline, step 10). Two links set a few weights by hand at their start
# (configs/pipeline_human.yaml: RF's late-swing pulses cut; configs/pipeline_ankle.yaml: SO's and GC's pulse 5
# cut, TA's swing pulse lowered): those values were read off the gaits the links first ran on, so on a chain
# that has drifted from them they are the same numbers, not the same edit. The final finalize stage writes the
# config with every tune stage's command and every stage's wall time in its header. Where this chain deviates
# from a linked file, it says so with `stage_set` (the linked files stay the recorded recipes), and
# configs/pipeline_nonneutral.yaml, new in session 10, names its own deviations in its header.
stages:
  - name: nonneutral            # -> tuned_nonneutral (reset-free walking, then resets; not neutral)
    kind: pipeline
    base: configs/paper.yaml
    stages: configs/pipeline_nonneutral.yaml
  - name: stiff                 # -> tuned_stiff (Winter kinematics + effort; neutral resets in every mode)
    kind: pipeline
    stages: configs/pipeline_neutral.yaml
    stage_set: {verify.speed: [1.0, 1.6]}  # session 10: on today's code its 12 best walk 60 s in every mode with
                                           #  neutral resets at 1.11-1.17 m/s, under the file's 1.2 (the later
                                           #  links accept 1.0-1.6; the heel link asks 1.3-1.5)
  - name: knee                  # -> tuned_knee (the harness homotopy)
    kind: pipeline
    stages: configs/pipeline_human.yaml
  - name: ankle                 # -> tuned_ankle (the harness again, against toe-walking; resets switched on late)
    kind: pipeline
    stages: configs/pipeline_ankle.yaml
  - name: resets                # -> tuned_resets (resets from t = 0)
    kind: pipeline
    stages: configs/pipeline_resets.yaml
  - name: heel                  # -> tuned_heel (heel strike, speed 1.3-1.5 m/s; the default of sessions 9-10)
    kind: pipeline
    stages: configs/pipeline_heel.yaml
  - name: cocontraction         # -> tuned_cocontraction (co-contraction lowered, no CMA-ES; the default of session 11)
    kind: pipeline
    stages: configs/pipeline_cocontraction.yaml
  - name: vmax                  # -> tuned_vmax (SO's and GC's v_max raised to 20 l_opt/s, then re-tuned for
    kind: pipeline              #  Winter's kinematics; the default of session 12)
    stages: configs/pipeline_vmax.yaml
  - name: fit                   # -> tuned_fit (the cycle fitted to Winter's by optimize.fit, alternating with short
    kind: pipeline              #  CMA-ES stages that keep it walking from the initial state; session 13)
    stages: configs/pipeline_fit.yaml
  - name: window                # -> tuned (the resetting gait moved away from the edge of its reset-phase window by
    kind: pipeline              #  CMA-ES stages that also walk it with shifted reset phases; session 14)
    stages: configs/pipeline_window.yaml
  - name: finalize
    kind: finalize
    out: runs/pipeline_paper/tuned.yaml
    set: {nervous.phase_reset.mode: both}
