# CORAL study: screening of the seed spar (templates/seed_spar.yaml) with coral-rao: the heave
# spring and the hull mass varied, natural periods and responses compared with the base case.
# It runs now (coral-rao exists) in a few seconds and is the study of tests/cli/coral_report.sh:
#   coral-report templates/studies/spar_screening.yaml -o spar_screening
# Study files live in templates/studies/ (not templates/): tests/cli/templates.sh runs every
# templates/*.yaml as a case. Keys: doc/drafts/coral-report.md, "Input reference".
coral_study: 1                     # study-file version
name: spar-screening               # default output folder name; letters, digits, - _ .
title: "Seed spar screening: heave spring and hull mass (coral-rao)"
description: "Three coral-rao variants of templates/seed_spar.yaml."
base_case: ../seed_spar.yaml       # case of every variant (relative to this file)
tool: coral-rao                    # tool of every variant unless a variant names another
arguments: [--no-plots]            # extra tool arguments of every variant
set:                               # --set overrides of every variant (applied first)
  analysis.frequency.omega: {min: 0.05, max: 1.6, n: 80}
  analysis.frequency.headings_deg: [0]   # one heading, 80 frequencies: a quick screening
variants:                          # run in parallel (-j); each in variants/<name>/
  - name: base                     # the base case as it is (the tables' reference)
  - name: stiff
    set: {"bodies[0].linear_stiffness[2][2]": 9.0e6}   # heave spring 6.062e6 -> 9.0e6 N/m
  - name: heavy
    set: {"bodies[0].mass": "45000 t"}                  # hull mass 41,772.7 t -> 45,000 t
quantities:                        # numbers read from each variant's out/ folder
  - {name: tn_heave, label: Heave period, unit: s, from: natural_periods.csv, select: {dof: heave}, column: period_s}
  - {name: tn_pitch, label: Pitch period, unit: s, from: summary.json, path: natural_periods, select: {dof: pitch},
     column: period_s}
  - {name: heave_std, label: Heave std 100yr, unit: m, from: response.csv, select: {sea_state: 100yr, dof: heave},
     column: std}
  - {name: surge_mpm, label: Surge MPM 1000yr, unit: m, from: response.csv, select: {sea_state: 1000yr, dof: surge},
     column: mpm_3h, precision: 5}
  - {name: rao_peak, label: Peak heave RAO, unit: m/m, from: rao.csv,
     select: {sea_state: none, dof: heave, heading_deg: 0}, column: amplitude, reduce: max}
tables:                            # one row per variant; reference adds % difference columns
  - {name: periods, title: Natural periods, quantities: [tn_heave, tn_pitch], reference: base}
  - {name: response, title: Responses, quantities: [heave_std, surge_mpm, rao_peak], reference: base,
     difference_decimals: 2}
figures:                           # overlay: one curve per variant from a CSV; bar: quantities per variant
  - {name: heave_rao, title: Heave RAO at 0 deg, from: rao.csv, x: omega_rad_s, y: amplitude,
     select: {sea_state: none, dof: heave, heading_deg: 0}, xlabel: "ω [rad/s]", ylabel: "Heave RAO [m/m]"}
  - {name: periods_bar, type: bar, title: Heave natural period per variant, quantities: [tn_heave],
     ylabel: "Period [s]"}
