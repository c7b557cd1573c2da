# CORAL study for tests/cli/study_derrick.sh: templates/studies/derrick.yaml with 6 s storms (2 s ramp)
# and without the coral-decay variant (too slow for the test budget). Plumbing only: the numbers of a
# 4-s record are not design values. Everything else (storm variants, quantities, tables, figures,
# the derrick section from derrick_reference.json) as in derrick.yaml; keep the two in step.
coral_study: 1
name: derrick-test
title: "TLP derrick tie-down, 6 s storms (CLI test only): accelerations, load breakdown and footing safety factors (Yang 2009, ch. 6)"
description: >-
  Four-column TLP with 8 FE tendons (EA tuned to the natural periods of table 6.5, C6-22) and the 8
  TTRs as an equivalent tensioner spring; derrick and substructure as dry rigid bodies on 3-directional
  footing springs. Three hurricanes of 6 s (test only) at 135 deg with the same seed. Data choices and gaps:
  doc/case-studies.md C6-1..C6-22.
base_case: ../tlp_derrick.yaml
tool: coral-sim
arguments: [--no-plots]
set:                                   # for every variant
  analysis.time.duration: 6            # [s] plumbing test (full study: 10800)
  analysis.time.ramp: 2                # [s] (full study: 100)
  analysis.time.seed: 1                # shared by all storms

variants:
  - name: storm-{hurricane}
    set:
      analysis.time.sea_state: "{hurricane}"
    matrix:
      hurricane: [10yr, 100yr, 1000yr]

quantities:
  # --- hull motion (fig. 6.11) and the periods API-4F uses
  - {name: surge_max, label: Surge max, unit: m, from: statistics.csv, select: {channel: tlp.surge}, column: max,
     variants: "storm-*"}
  - {name: heave_min, label: Set-down (heave min), unit: m, from: statistics.csv, select: {channel: tlp.heave},
     column: min, variants: "storm-*"}
  - {name: tilt_wave, label: Wave-band tilt max, unit: deg, from: derrick.json, path: hull_motion.wave_tilt_max_deg,
     variants: "storm-*"}
  - {name: t_wave_tilt, label: Tilt wave period, unit: s, from: derrick.json, path: hull_motion.wave_period_tilt_s,
     variants: "storm-*"}
  - {name: t_wave_heave, label: Heave wave period, unit: s, from: derrick.json, path: hull_motion.wave_period_heave_s,
     variants: "storm-*"}
  - {name: t_nat_pitch, label: Pitch natural period, unit: s, from: derrick.json,
     path: hull_motion.natural_period_pitch_s, variants: "storm-*"}
  - {name: t_nat_heave, label: Heave natural period, unit: s, from: derrick.json,
     path: hull_motion.natural_period_heave_s, variants: "storm-*"}
  # --- accelerations at the substructure CoG (index 3) and the derrick CoG (index 4), tables 6.10-6.12
  - {name: ah_coupled_sub, label: Horizontal coupled sub-CG, unit: m/s², from: derrick.json,
     path: accelerations, select: {point: sub_cg}, column: coupled_horizontal_m_s2, precision: 3, variants: "storm-*"}
  - {name: ah_coupled_up, label: Horizontal coupled up-CG, unit: m/s², from: derrick.json,
     path: accelerations, select: {point: up_cg}, column: coupled_horizontal_m_s2, precision: 3, variants: "storm-*"}
  - {name: ah_revised_sub, label: Horizontal API revised sub-CG, unit: m/s², from: derrick.json,
     path: accelerations, select: {point: sub_cg}, column: revised_horizontal_m_s2, precision: 3, variants: "storm-*"}
  - {name: ah_revised_up, label: Horizontal API revised up-CG, unit: m/s², from: derrick.json,
     path: accelerations, select: {point: up_cg}, column: revised_horizontal_m_s2, precision: 3, variants: "storm-*"}
  - {name: ah_api_wave_up, label: Horizontal API-4F wave period up-CG, unit: m/s², from: derrick.json,
     path: "accelerations[4].api4f_wave_period", column: horizontal_m_s2, precision: 3, variants: "storm-*"}
  - {name: ah_api_surge_up, label: Horizontal API-4F + surge wave period up-CG, unit: m/s², from: derrick.json,
     path: "accelerations[4].api4f_wave_period", column: horizontal_with_surge_m_s2, precision: 3,
     variants: "storm-*"}
  - {name: ah_api_nat_up, label: Horizontal API-4F natural period up-CG, unit: m/s², from: derrick.json,
     path: "accelerations[4].api4f_natural_period", column: horizontal_m_s2, precision: 3, variants: "storm-*"}
  - {name: av_coupled, label: Vertical coupled up-CG, unit: m/s², from: derrick.json,
     path: accelerations, select: {point: up_cg}, column: coupled_vertical_m_s2, precision: 3, variants: "storm-*"}
  - {name: av_revised, label: Vertical API revised up-CG, unit: m/s², from: derrick.json,
     path: accelerations, select: {point: up_cg}, column: revised_vertical_m_s2, precision: 3, variants: "storm-*"}
  - {name: av_api_wave, label: Vertical API-4F wave period up-CG, unit: m/s², from: derrick.json,
     path: "accelerations[4].api4f_wave_period", column: vertical_m_s2, precision: 3, variants: "storm-*"}
  - {name: av_api_nat, label: Vertical API-4F natural period up-CG, unit: m/s², from: derrick.json,
     path: "accelerations[4].api4f_natural_period", column: vertical_m_s2, precision: 3, variants: "storm-*"}
  # --- load totals vs sums of maxima (figs. 6.13-6.17), kN and kN m
  - {name: der_fh_total, label: Derrick horizontal force total, unit: kN, from: derrick.json,
     path: "bodies[0].maxima_N_Nm.f_horizontal", column: total, scale: 0.001, variants: "storm-*"}
  - {name: der_fh_sum, label: Derrick horizontal force sum of maxima, unit: kN, from: derrick.json,
     path: "bodies[0].maxima_N_Nm.f_horizontal", column: sum_of_maxima, scale: 0.001, variants: "storm-*"}
  - {name: der_m_total, label: Derrick heeling moment total, unit: kN·m, from: derrick.json,
     path: "bodies[0].maxima_N_Nm.m_overturning", column: total, scale: 0.001, variants: "storm-*"}
  - {name: der_m_sum, label: Derrick heeling moment sum of maxima, unit: kN·m, from: derrick.json,
     path: "bodies[0].maxima_N_Nm.m_overturning", column: sum_of_maxima, scale: 0.001, variants: "storm-*"}
  - {name: sub_fh_total, label: Derrick + substructure horizontal force total, unit: kN, from: derrick.json,
     path: "bodies[1].maxima_N_Nm.f_horizontal", column: total, scale: 0.001, variants: "storm-*"}
  - {name: sub_fh_sum, label: Derrick + substructure horizontal force sum of maxima, unit: kN, from: derrick.json,
     path: "bodies[1].maxima_N_Nm.f_horizontal", column: sum_of_maxima, scale: 0.001, variants: "storm-*"}
  - {name: sub_m_total, label: Derrick + substructure heeling moment total, unit: kN·m, from: derrick.json,
     path: "bodies[1].maxima_N_Nm.m_overturning", column: total, scale: 0.001, variants: "storm-*"}
  - {name: sub_m_sum, label: Derrick + substructure heeling moment sum of maxima, unit: kN·m, from: derrick.json,
     path: "bodies[1].maxima_N_Nm.m_overturning", column: sum_of_maxima, scale: 0.001, variants: "storm-*"}
  # --- footing demands (tables 6.13-6.18, fig. 6.18), kN
  - {name: der_slip, label: Derrick footing slip force, unit: kN, from: derrick.json,
     path: "bodies[0].footing_demand", column: slip_N, scale: 0.001, variants: "storm-*"}
  - {name: der_shear, label: Derrick footing shear force, unit: kN, from: derrick.json,
     path: "bodies[0].footing_demand", column: shear_N, scale: 0.001, variants: "storm-*"}
  - {name: der_uplift, label: Derrick footing uplift, unit: kN, from: derrick.json,
     path: "bodies[0].footing_demand", column: uplift_N, scale: 0.001, variants: "storm-*"}
  - {name: sub_slip, label: Substructure footing slip force, unit: kN, from: derrick.json,
     path: "bodies[1].footing_demand", column: slip_N, scale: 0.001, variants: "storm-*"}
  - {name: sub_shear, label: Substructure footing shear force, unit: kN, from: derrick.json,
     path: "bodies[1].footing_demand", column: shear_N, scale: 0.001, variants: "storm-*"}
  - {name: sub_uplift, label: Substructure footing uplift, unit: kN, from: derrick.json,
     path: "bodies[1].footing_demand", column: uplift_N, scale: 0.001, variants: "storm-*"}

tables:
  - name: motion
    title: "Hull motion and the periods the API-4F variants use (natural: table 6.5; wave: wave-band spectral peak)"
    quantities: [surge_max, heave_min, tilt_wave, t_wave_tilt, t_wave_heave, t_nat_pitch, t_nat_heave]
    variants: "storm-*"
  - name: accelerations
    title: "Accelerations at the derrick CoG by method (tables 6.10-6.12)"
    quantities: [ah_coupled_sub, ah_coupled_up, ah_revised_sub, ah_revised_up, ah_api_wave_up, ah_api_surge_up,
                 ah_api_nat_up, av_coupled, av_revised, av_api_wave, av_api_nat]
    variants: "storm-*"
  - name: totals
    title: "Phased total load vs sum of the component maxima (figs. 6.13-6.17)"
    quantities: [der_fh_total, der_fh_sum, der_m_total, der_m_sum, sub_fh_total, sub_fh_sum, sub_m_total, sub_m_sum]
    variants: "storm-*"
  - name: footings
    title: "Footing demands: slip (along the rail), shear (across) and uplift maxima (tables 6.13-6.18)"
    quantities: [der_slip, der_shear, der_uplift, sub_slip, sub_shear, sub_uplift]
    variants: "storm-*"

figures:
  - {name: acc_horizontal_bar, type: bar, title: "Horizontal acceleration at the derrick CoG by method",
     quantities: [ah_coupled_up, ah_revised_up, ah_api_wave_up, ah_api_surge_up, ah_api_nat_up], variants: "storm-*",
     ylabel: "Acceleration [m/s²]"}
  - {name: acc_vertical_bar, type: bar, title: "Vertical acceleration at the derrick CoG by method",
     quantities: [av_coupled, av_revised, av_api_wave, av_api_nat], variants: "storm-*", ylabel: "Acceleration [m/s²]"}
  - {name: uplift_1000yr, title: "Up-wave footing vertical reactions, 1000-year hurricane (fig. 6.18)",
     from: timeseries.csv, x: time, y: sub_foot_pm.fz, y_scale: 0.001, variants: "storm-1000yr",
     xlabel: "Time [s]", ylabel: "Substructure footing pm Fz [kN]"}
  - {name: derrick_uplift_1000yr, title: "Upper-derrick up-wave footing vertical reaction, 1000-year hurricane (fig. 6.18)",
     from: timeseries.csv, x: time, y: up_foot_pm.fz, y_scale: 0.001, variants: "storm-1000yr",
     xlabel: "Time [s]", ylabel: "Derrick footing pm Fz [kN]"}
  - {name: derrick_fx_1000yr, title: "Upper-derrick force breakdown Fx, 1000-year hurricane (fig. 6.12)",
     from: derrick_loads.csv, x: time_s, y: derrick.total.fx_N, y_scale: 0.001, variants: "storm-1000yr",
     xlabel: "Time [s]", ylabel: "Total Fx on the derrick [kN]"}
