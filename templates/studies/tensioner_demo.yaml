# CORAL study: the tensioner study of templates/studies/tensioner.yaml at a reduced duration, for
# `make demo` (a few minutes on 2 cores once coral-sim and coral-decay exist):
#   coral-report templates/studies/tensioner_demo.yaml -o demo/tensioner
# Differences from the full study: 600 s storms (100 s ramp) instead of 3 hours, dt 0.125 s and 100
# wave components instead of 0.1 s and 200, shorter decay records. The statistics of 500 s of record
# are not design values (the 3-hour MPM column is an extrapolation); the report says so in its
# description. Everything else (variants, seeds,
# quantities, tables, figures, and what the base case and tools must provide) is as in
# tensioner.yaml: read its header.
# Not in the study yet: the static heave test curves (figs. 4.4-4.5: force vs heave, stroke vs riser
# tension), which need coral-static with tensioners on riser nodes (in progress).
coral_study: 1
name: tensioner-demo
title: "Seed spar: linear vs nonlinear tensioner, reduced-duration demo (Yang 2009, ch. 4)"
description: >-
  Eight TTRs on hydro-pneumatic tensioners: the nonlinear gas-law model (z0 = 25 ft, n = 1.1,
  friction, stroke limits ±12.5 ft) against the linear spring of the same small-stroke stiffness
  (757.75 kN/m with a 518.1 kN·s/m dashpot). Free decay in calm water and three hurricanes of
  600 s (demo: not design values) with the same wave and wind seeds. Open data gaps: doc/case-studies.md C4-7, C4-11.
base_case: ../seed_spar_coupled.yaml   # see tensioner.yaml
tool: coral-sim
set:                                   # for every variant
  analysis.time.duration: 600          # [s] demo storms (full study: 10800)
  analysis.time.ramp: 100              # [s] excluded from the statistics and spectra
  analysis.time.seed: 1                # shared by all storms: compared variants see the same sea
  analysis.time.dt: 0.125              # [s] demo step (base case: 0.1). All six storms complete at 0.125 s
                                       # (doc/drafts/tensioner-robust.md); at 0.25 s the 1000-year nonlinear
                                       # storm still stops at 576.5 s (riser ttr4 line Newton, open)
  analysis.time.wave_grid.n: 100       # demo wave components (base case: 200)

variants:
  - name: decay-{model}
    tool: coral-decay
    arguments: [--no-plots]
    set:
      "connectors[8].mu": 0              # C4-15: no keel-guide friction in the decay tests (§ 4.5)
      "connectors[8].mu_static": 0
      "connectors[9].mu": 0
      "connectors[9].mu_static": 0
      "connectors[10].mu": 0
      "connectors[10].mu_static": 0
      "connectors[11].mu": 0
      "connectors[11].mu_static": 0
      "connectors[12].mu": 0
      "connectors[12].mu_static": 0
      "connectors[13].mu": 0
      "connectors[13].mu_static": 0
      "connectors[14].mu": 0
      "connectors[14].mu_static": 0
      "connectors[15].mu": 0
      "connectors[15].mu_static": 0
      analysis.decay.tests:
        - {body: spar, dof: surge, force: "1000 kN", duration: 1200, dt: 0.5}
        - {body: spar, dof: heave, force: "44482 kN", duration: 200, dt: 0.2}
        - {body: spar, dof: pitch, force: "271150 kN*m", duration: 300, dt: 0.2}
    matrix:
      model: &models
        linear:
          set:
            "connectors[0].model": linear
            "connectors[1].model": linear
            "connectors[2].model": linear
            "connectors[3].model": linear
            "connectors[4].model": linear
            "connectors[5].model": linear
            "connectors[6].model": linear
            "connectors[7].model": linear
        nonlinear:
          set:
            "connectors[0].model": nonlinear
            "connectors[1].model": nonlinear
            "connectors[2].model": nonlinear
            "connectors[3].model": nonlinear
            "connectors[4].model": nonlinear
            "connectors[5].model": nonlinear
            "connectors[6].model": nonlinear
            "connectors[7].model": nonlinear
  - name: storm-{model}-{hurricane}
    arguments: [--no-plots]
    set:
      analysis.time.sea_state: "{hurricane}"
    matrix:
      model: *models
      hurricane: [10yr, 100yr, 1000yr]
  - name: heave-{model}               # static heave test (figs. 4.4-4.5): calm water, vertical force on the hull
    tool: coral-static                 # from -50 to +50 MN in 10 MN steps (heave_curve.csv)
    arguments: [--heave-curve, --max-force, "5e7", --steps, "10"]
    matrix:
      model: *models

quantities:
  # --- static heave test (figs. 4.4-4.5): heave_curve.csv of coral-static
  - {name: heave_m20, label: Heave at -20 MN, unit: m, from: heave_curve.csv, select: {force_N: -20000000},
     column: spar.heave_m, precision: 4, variants: "heave-*"}
  - {name: heave_p20, label: Heave at +20 MN, unit: m, from: heave_curve.csv, select: {force_N: 20000000},
     column: spar.heave_m, precision: 4, variants: "heave-*"}
  - {name: stroke_m50, label: Stroke at -50 MN, unit: m, from: heave_curve.csv, select: {force_N: -50000000},
     column: ttr1_tensioner.stroke_m, precision: 4, variants: "heave-*"}
  - {name: stroke_p50, label: Stroke at +50 MN, unit: m, from: heave_curve.csv, select: {force_N: 50000000},
     column: ttr1_tensioner.stroke_m, precision: 4, variants: "heave-*"}
  # --- free decay (table 4.4)
  - {name: tn_surge, label: Surge period, unit: s, from: natural_periods.csv, select: {dof: surge}, column: period_s,
     variants: "decay-*"}
  - {name: tn_heave, label: Heave period, unit: s, from: natural_periods.csv, select: {dof: heave}, column: period_s,
     variants: "decay-*"}
  - {name: tn_pitch, label: Pitch period, unit: s, from: natural_periods.csv, select: {dof: pitch}, column: period_s,
     variants: "decay-*"}
  - {name: zeta_heave, label: Heave damping, unit: "% critical", from: natural_periods.csv, select: {dof: heave},
     column: damping_ratio, scale: 100, precision: 3, variants: "decay-*"}
  - {name: zeta_pitch, label: Pitch damping, unit: "% critical", from: natural_periods.csv, select: {dof: pitch},
     column: damping_ratio, scale: 100, precision: 3, variants: "decay-*"}
  # --- storms (table 4.5 and figs. 4.10-4.20)
  - {name: surge_max, label: Surge max, unit: m, from: statistics.csv, select: {channel: spar.surge}, column: max,
     variants: "storm-*"}
  - {name: surge_mean, label: Surge mean, unit: m, from: statistics.csv, select: {channel: spar.surge}, column: mean,
     variants: "storm-*"}
  - {name: heave_mean, label: Heave mean, unit: m, from: statistics.csv, select: {channel: spar.heave}, column: mean,
     variants: "storm-*"}
  - {name: heave_std, label: Heave std, unit: m, from: statistics.csv, select: {channel: spar.heave}, column: std,
     variants: "storm-*"}
  - {name: heave_max, label: Heave max, unit: m, from: statistics.csv, select: {channel: spar.heave}, column: max,
     variants: "storm-*"}
  - {name: pitch_max, label: Pitch max, unit: deg, from: statistics.csv, select: {channel: spar.pitch}, column: max,
     variants: "storm-*"}                                   # coral-sim writes rotations in degrees
  - {name: pitch_std, label: Pitch std, unit: deg, from: statistics.csv, select: {channel: spar.pitch}, column: std,
     variants: "storm-*"}
  - {name: stroke_std, label: Stroke std, unit: m, from: statistics.csv, select: {channel: ttr1_tensioner.stroke},
     column: std, variants: "storm-*"}
  - {name: stroke_max, label: Stroke max, unit: m, from: statistics.csv, select: {channel: ttr1_tensioner.stroke},
     column: max, variants: "storm-*"}
  - {name: stroke_min, label: Stroke min, unit: m, from: statistics.csv, select: {channel: ttr1_tensioner.stroke},
     column: min, variants: "storm-*"}
  - {name: riser_tension_max, label: Riser top tension max, unit: kN, from: statistics.csv,
     select: {channel: ttr1_tensioner.riser_tension}, column: max, scale: 0.001, precision: 5, variants: "storm-*"}
  - {name: riser_tension_std, label: Riser top tension std, unit: kN, from: statistics.csv,
     select: {channel: ttr1_tensioner.riser_tension}, column: std, scale: 0.001, variants: "storm-*"}

tables:
  - name: heave_test
    title: "Static heave test, nonlinear vs linear tensioner (figs. 4.4-4.5)"
    quantities: [heave_m20, heave_p20, stroke_m50, stroke_p50]
    variants: "heave-*"
    reference: heave-linear
  - name: decay
    title: "Natural periods and damping, nonlinear vs linear tensioner (table 4.4)"
    quantities: [tn_surge, tn_heave, tn_pitch, zeta_heave, zeta_pitch]
    variants: "decay-*"
    reference: decay-linear
  - name: storms
    title: "Storm statistics, nonlinear vs linear tensioner per hurricane (table 4.5)"
    quantities: [surge_mean, surge_max, heave_mean, heave_std, heave_max, pitch_std, pitch_max, stroke_std, stroke_max,
                 stroke_min, riser_tension_max, riser_tension_std]
    variants: "storm-*"
    reference: "storm-linear-{hurricane}"

figures:
  - {name: heave_curve, title: "Static heave test: hull heave vs vertical force (fig. 4.4)", from: heave_curve.csv,
     x: force_N, x_scale: 1.0e-6, y: spar.heave_m, variants: "heave-*", xlabel: "Vertical force on the hull [MN]",
     ylabel: "Heave [m]"}
  - {name: stroke_tension_curve, title: "Static heave test: stroke vs riser top tension (fig. 4.5)",
     from: heave_curve.csv, x: ttr1_tensioner.riser_tension_N, x_scale: 1.0e-3, y: ttr1_tensioner.stroke_m,
     variants: "heave-*", xlabel: "Riser top tension [kN]", ylabel: "Stroke [m]", y_range: [-5, 5],
     markers: [{y: 3.81, label: "up-stroke limit 12.5 ft"}, {y: -3.81, label: "down-stroke limit 12.5 ft"}]}
  - {name: decay_periods, type: bar, title: "Free-decay natural periods", quantities: [tn_heave, tn_pitch],
     variants: "decay-*", ylabel: "Period [s]"}
  - {name: decay_damping, type: bar, title: "Free-decay damping ratios", quantities: [zeta_heave, zeta_pitch],
     variants: "decay-*", ylabel: "Damping [% critical]"}
  - {name: heave_std_bar, type: bar, title: "Heave standard deviation per storm", quantities: [heave_std],
     variants: "storm-*", ylabel: "Heave std [m]"}
  - {name: stroke_bar, type: bar, title: "Stroke extremes per storm", quantities: [stroke_max, stroke_min],
     variants: "storm-*", ylabel: "Stroke [m]", y_range: [-4.5, 4.5]}
  - {name: stroke_1000yr, title: "Stroke history, 1000-year hurricane", from: timeseries.csv, x: time,
     y: ttr1_tensioner.stroke, variants: "storm-*-1000yr", xlabel: "Time [s]", ylabel: "Stroke [m]", y_range: [-6, 6],
     markers: [{y: 3.81, label: "up-stroke limit 12.5 ft"}, {y: -3.81, label: "down-stroke limit 12.5 ft"}]}
  - {name: stroke_100yr, title: "Stroke history, 100-year hurricane", from: timeseries.csv, x: time,
     y: ttr1_tensioner.stroke, variants: "storm-*-100yr", xlabel: "Time [s]", ylabel: "Stroke [m]", y_range: [-6, 6],
     markers: [{y: 3.81, label: "up-stroke limit 12.5 ft"}, {y: -3.81, label: "down-stroke limit 12.5 ft"}]}
  - {name: heave_spectrum_100yr, title: "Heave spectrum, 100-year hurricane", from: spectra.csv, x: omega_rad_s,
     y: spar.heave, variants: "storm-*-100yr", xlabel: "ω [rad/s]", ylabel: "S heave [m²·s/rad]", x_range: [0, 1.5]}
  - {name: heave_spectrum_1000yr, title: "Heave spectrum, 1000-year hurricane", from: spectra.csv, x: omega_rad_s,
     y: spar.heave, variants: "storm-*-1000yr", xlabel: "ω [rad/s]", ylabel: "S heave [m²·s/rad]", x_range: [0, 1.5]}
  - {name: stroke_spectrum_1000yr, title: "Stroke spectrum, 1000-year hurricane", from: spectra.csv, x: omega_rad_s,
     y: ttr1_tensioner.stroke, variants: "storm-*-1000yr", xlabel: "ω [rad/s]", ylabel: "S stroke [m²·s/rad]",
     x_range: [0, 1.5]}
