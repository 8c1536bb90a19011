# The project's accuracy gate: `rubberfric evaluate BAG... --gate config/gate.yaml` exits 1 and
# prints one line per limit a tire misses. `default:` applies to every tire; a section named
# after a tire (`fl:`) overrides limits for that tire only. Limits without ground truth in the
# bag (force_rms_percent, load_rms_percent, mu_error, coverage_*) fail with "no ground truth";
# leave them out to gate a real drive on the health limits alone. A limit on something the drive
# did not exercise (the friction level of a tire that never slid) is skipped, not failed.
#
# A regression gate, measured on the version 0.3 bundled bags (a real tire's laws, nominal
# calibration, their vehicle.yaml; README, "Figures on the realistic world"): every tire of every
# bundled bag passes with a margin of about 15 %; a tread sensor reading 1.5 times, a contact
# length stuck at one value or an effective_radius 3 % off fail. Where the figures are far from
# the targets (force and Fz 3 %, the friction level, its coverage) the limits say what is
# reached, not what is wanted: tighten them as the estimator improves.
default:
  # Accuracy against ground truth.
  force_rms_percent: 7.0      # RMS of the (Fx, Fy) error, % of mean true Fz (target 3; worst 6.11)
  load_rms_percent: 6.2       # RMS of the Fz error once measured, % of mean true Fz (worst 5.38)
  mu_error: 0.28              # mean |friction level - true road friction| while sliding (worst 0.23)
  # coverage_min: 0.90        # of Fz and the level together: Fz 0.96-1.0 on every tire, the level
  #                           # 0.12-1.0 (its shared bias is not learned yet); not set until it is
  # coverage_max: 0.99        # the contract's upper bound; not met: most Fz bands cover 100 %
  answered_min: 0.99          # share of cycles with status OK (all 1.0)
  # Health without ground truth: consistency of the filters and of the tread sensor.
  load_nis_max: 2.0           # mean NIS of the load filter (1 if consistent; bundled 0.23-0.96)
  load_nis_min: 0.1           # far below 1: a contact length that does not move (stuck sensor)
  load_nis_above_max: 0.15    # share above the 97.5 % point of chi2(1) (2.5 % if consistent)
  # load_nis_outside_max: 0.15  # two-sided share (5 % if consistent); not set
  mu_nis_max: 3.0             # mean NIS of the friction-level filter (bundled 0.05-1.80)
  mu_nis_above_max: 0.2       # (bundled at most 0.08)
  # mu_nis_min, mu_nis_outside_max: not set. The friction-level filter is cautious (mean NIS
  # below 0.4 on most dry tires): its variance carries the consider bias of the pressure model.
  tread_force_rms_percent: 7.0  # tread-measured vs model force, % of model Fz (bundled <= 5.9)
  passes_gated_max: 0.15      # share of tread passes a filter gate rejected (bundled <= 0.06)
  passes_refused_max: 0.05    # share of tread passes refused as invalid (bundled 0)
  cycles_refused_max: 0.01    # share of cycles refused for stale or invalid inputs (bundled 0)
  # The vehicle's load law (the four loads against m g, with vehicle_mass): a vehicle_mass 1.5
  # times the car's has every round rejected (NIS about 80) and learns nothing.
  load_law_nis_max: 3.0       # mean NIS of its rounds (bundled 0.09-0.20: cautious)
  load_law_gated_max: 0.2     # share of rounds rejected (bundled 0)
  # calibration_drift_max: not set. Over a whole bag it is the learning itself (bundled bags
  # 0.05-0.20: the load-law exponent learned from 0); a drive started from a saved calibration
  # is where a limit means something (a real change of the tire or the car).
