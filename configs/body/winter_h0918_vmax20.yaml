# The default body preset (winter_h0918.yaml) with one substitute changed: the maximum shortening speed v_max of
# soleus (SO) and gastrocnemius (GC), 20 l_opt/s instead of 10. OUR CHOICE, measured reason (session 12):
# - With a rigid tendon (length_model: fibre) the fibres of eq. 1 shorten at the whole musculotendon rate. In
#   Winter's push-off the ankle plantarflexes at 3-4.6 rad/s, so SO's and GC's fibres shorten at 0.3-0.6 v_max,
#   where eq. 1's h = 1 + tanh(3 eta) leaves 6-30 % of F_max: at 48-58 % of the cycle this body falls up to
#   66 N m short of Winter's ankle moment even at full activation. With v_max 20 for SO and GC alone the
#   shortfall is 0 (python docs/gait/effort_floor.py; docs/gait/pulse_fit_winter.txt).
# - Physiologically, a rigid-tendon v_max is an effective value: in human walking the triceps surae fascicles
#   shorten much more slowly than the musculotendon unit, the Achilles tendon stretching and recoiling
#   (Fukunaga et al. 2001, Proc R Soc B 268:229; Lichtwark & Wilson 2006, J Exp Biol 209:4379; cited from the
#   literature, not in shared/reference). Aoi's own v_max and tendon model are unknown (body_params.md).
# c_PD of SO and GC keeps the base's number (0.1 F_max / 10 l_opt/s, a project choice), not re-derived.
preset: winter_h0918_vmax20
base: winter_h0918.yaml
source: "SUBSTITUTE preset: winter_h0918 (segments c1, sole points c5, muscles b1 + c3) with SO and GC v_max = 20 l_opt/s (OUR CHOICE, the push-off of Winter's gait; header of this file)"
set:
  muscles.SO.v_max_lopt_per_s: 20.0
  muscles.GC.v_max_lopt_per_s: 20.0
  muscles.source: "SUBSTITUTE: as winter_h0918 (F_max, l_opt from SCONE H0918 b1; moment arms and MTU lengths c3; v_max = 10 l_opt/s, OpenSim convention b2; c_PD = 0.1 F_max / v_max and k_PE = 0.01 F_max, project choices), except SO and GC v_max = 20 l_opt/s: OUR CHOICE, an effective v_max for a rigid tendon, so that Winter's push-off moment is within reach (header of body/winter_h0918_vmax20.yaml); their c_PD keeps the base's value"
