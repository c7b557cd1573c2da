# CORAL study: tendon loss of the ETLP (Yang 2009, chapter 5: tables 5.5-5.6, figs. 5.5-5.31)
# on templates/etlp_tendon_loss.yaml (read its header: frames, tendon numbering, data choices C5-*).
#   coral-report templates/studies/tendon_loss_demo.yaml -o tendon-loss-demo -j 2
# doc/drafts/tendon-loss-study.md explains every quantity and what it is compared with.
#
# Variants:
#   decay-<condition>        coral-decay, calm water: surge / heave / pitch periods and damping (table 5.6),
#                            condition intact | missing1 (tendon2 removed) | missing2 (tendon2+3 removed)
#   offset-<condition>       coral-static --moored --offset-direction 0: in-line (45 deg) offset and set-down
#                            under a horizontal load of 0..45 MN (fig. 5.5), hull hydrostatics from its
#                            members (C5-17), condition intact | missing1 | missing2
#   storm-<hurricane>-<case> coral-sim storms, hurricane 10yr | 100yr | 1000yr (table 5.5, 45 deg), case:
#       intact
#       break1_tr / break1_nt      tendon2 (up-wave) broken at the top: transient = at the instant of its
#                                  largest top tension in [15, 20] s; non-transient = missing from the start
#       break2_tr / break2_nt      + tendon3 broken at 25 s / both missing from the start
#       unlatch1_tr / unlatch1_nt  tendon8 (down-wave) unlatched at the bottom at the instant of its smallest
#                                  bottom tension in [15, 20] s, with the down-stroke model (1.016 m to
#                                  the pins, friction 0.1); non-transient = removed from the start, its wet
#                                  weight (3.683 MN) hung at its porch as a constant force (C5-14)
#       unlatch2_tr / unlatch2_nt  + tendon9 unlatched at 25 s / both removed, both weights hung
# All storms share the wave and wind seed (analysis.time.seed): compared variants see the same sea.
# Storms of 30 s (10 s ramp excluded from the statistics) - NOT design values (the dissertation runs 3 hours).
coral_study: 1
name: tendon-loss-demo
title: "ETLP tendon loss: break at the top, unlatch at the bottom, transient vs non-transient (Yang 2009, ch. 5)"
description: >-
  Twelve FE tendons (EA tuned to the 4.01 s heave period of table 5.6, C5-13), hull from coral-hydro
  (data/etlp), risers as their top tension (C5-10), 45-deg waves, wind and current of table 5.5.
  Storms of 30 s with a 10 s ramp (reduced: statistics of so short a record are not design values).
  Neighbouring-tendon maxima are compared with the intact storm of the same hurricane: the transient
  overshoot is the difference of the transient and non-transient "% vs intact" columns. Non-transient
  unlatch = tendon removed, its wet weight hung at the porch (no hanging-tendon dynamics). Open data gaps:
  doc/case-studies.md C5-5 (hull geometry), C5-8 (damping of the damaged cases), C5-10 (risers).
base_case: ../etlp_tendon_loss.yaml
tool: coral-sim
set:                                   # for every variant
  analysis.time.duration: 30         # [s]
  analysis.time.ramp: 10              # [s] excluded from the statistics
  analysis.time.seed: 1                # shared by all storms
  analysis.time.dt: 0.2                # [s]
  analysis.time.wave_grid.n: 60         # wave components (equal energy)
  analysis.simulation.output_interval: 0.2  # [s] every step

variants:
  - name: decay-{condition}
    tool: coral-decay
    arguments: [--no-plots]
    set:
      analysis.decay.tests:
        - {body: etlp, dof: surge, force: 1.0e6, duration: 400, dt: 2.0}
        - {body: etlp, dof: heave, force: 3.0e7, duration: 16, dt: 0.1}
        - {body: etlp, dof: pitch, force: 2.0e9, duration: 16, dt: 0.1}
    matrix:
      condition:
        intact: {}
        missing1:
          set:
            events: [{type: break, line: tendon2, transient: false}]
  - name: offset-{condition}
    tool: coral-static
    arguments: [--moored, --offset-direction, "0", --max-force, "4.0e+07", --steps, "2"]
    set:                               # C5-17: coral-static needs a hull without WAMIT data (it takes weight =
                                       # buoyancy at rest for WAMIT bodies: no tendon pretension); the members
                                       # give the hydrostatics (77,840 m^3, hydro_etlp.yaml E4) and the mass is
                                       # set so that the tendons keep 15.96 MN each: 79,786 - 19,529.7 t (risers in it)
      bodies[0].hydrodynamics: null
      bodies[0].mass: "60256 t"
      "line_types[0].mbl": 1.2e8       # the static solver refuses tensions above MBL; two missing: tendon1 > 60 MN
      "bodies[0].morison_members[0].loads": full
      "bodies[0].morison_members[1].loads": full
      "bodies[0].morison_members[2].loads": full
      "bodies[0].morison_members[3].loads": full
      "bodies[0].morison_members[4].loads": full
      "bodies[0].morison_members[5].loads": full
      "bodies[0].morison_members[6].loads": full
      "bodies[0].morison_members[7].loads": full
      "bodies[0].morison_members[8].loads": full
      "bodies[0].morison_members[9].loads": full
      "bodies[0].morison_members[10].loads": full
      "bodies[0].morison_members[11].loads": full
    matrix:
      condition:
        intact: {}
        missing1:
          set:
            events: [{type: break, line: tendon2, transient: false}]
  - name: recoil-{mesh}                # C5-18: the unlatch recoil at the top needs dt ~ 1-2 ms (axial wave)
    arguments: [--no-plots]
    set:
      analysis.time.sea_state: calm
      analysis.time.duration: 0.9
      analysis.time.ramp: 0
      analysis.simulation.line_axial_damping: 0.05
      events: [{type: unlatch, line: tendon8, end: end_a, when: {time_s: 0.5}, downstroke: {travel: 1.016, friction: 0.1}}]
    matrix:
      mesh:
        e24:
          set: {analysis.time.dt: 0.004, analysis.simulation.output_interval: 0.004, "lines[7].segments[0].elements": 24}
  - name: storm-{hurricane}-{case}
    arguments: [--no-plots]
    set:
      analysis.time.sea_state: "{hurricane}"
    matrix:
      hurricane: [1000yr]
      case:
        intact: {}
        break1_tr:
          set:
            events: [{type: break, line: tendon2, end: end_b, when: {max_tension_between_s: [15, 20]}}]
        break1_nt:
          set:
            events: [{type: break, line: tendon2, transient: false}]
        unlatch1_tr:
          set:
            events: [{type: unlatch, line: tendon8, end: end_a, when: {min_tension_between_s: [15, 20]},
                      downstroke: {travel: 1.016, friction: 0.1}}]

quantities:
  # --- free decay (table 5.6)
  - {name: tn_surge, label: Surge period, unit: s, from: natural_periods.csv, select: {dof: surge}, column: period_s,
     variants: "decay-*"}
  - {name: tn_heave, label: Heave period, unit: s, from: natural_periods.csv, select: {dof: heave}, column: period_s,
     variants: "decay-*"}
  - {name: tn_pitch, label: Pitch period, unit: s, from: natural_periods.csv, select: {dof: pitch}, column: period_s,
     variants: "decay-*"}
  - {name: zeta_surge, label: Surge damping, unit: "% critical", from: natural_periods.csv, select: {dof: surge},
     column: damping_ratio, scale: 100, precision: 3, variants: "decay-*"}
  - {name: zeta_heave, label: Heave damping, unit: "% critical", from: natural_periods.csv, select: {dof: heave},
     column: damping_ratio, scale: 100, precision: 3, variants: "decay-*"}
  - {name: zeta_pitch, label: Pitch damping, unit: "% critical", from: natural_periods.csv, select: {dof: pitch},
     column: damping_ratio, scale: 100, precision: 3, variants: "decay-*"}
  # --- static offset curve (fig. 5.5): offset_curve.csv of coral-static
  - {name: offset_20, label: Offset at 20 MN, unit: m, from: offset_curve.csv, select: {force_N: 20000000},
     column: offset_m, variants: "offset-*"}
  - {name: setdown_20, label: Set-down at 20 MN, unit: m, from: offset_curve.csv, select: {force_N: 20000000},
     column: set_down_m, variants: "offset-*"}
  - {name: offset_fmax, label: Offset at the largest load, unit: m, from: offset_curve.csv, column: offset_m,
     reduce: last, variants: "offset-*"}
  - {name: setdown_fmax, label: Set-down at the largest load, unit: m, from: offset_curve.csv, column: set_down_m,
     reduce: last, variants: "offset-*"}
  - {name: pitch_fmax, label: Pitch at the largest load, unit: deg, from: offset_curve.csv, column: pitch_deg,
     reduce: last, precision: 3, variants: "offset-*"}
  - {name: t1_fmax, label: Tendon1 tension at the largest load, unit: kN, from: offset_curve.csv,
     column: tension_tendon1_N, reduce: last, scale: 0.001, precision: 5, variants: "offset-*"}
  # --- storms (figs. 5.13-5.27): statistics after the ramp (statistics.csv)
  - {name: heave_mean, label: Heave mean, unit: m, from: statistics.csv, select: {channel: etlp.heave}, column: mean,
     variants: "storm-*"}
  - {name: heave_rms, label: Heave RMS, unit: m, from: statistics.csv, select: {channel: etlp.heave}, column: std,
     variants: "storm-*"}
  - {name: setdown_max, label: Max set-down, unit: m, from: statistics.csv, select: {channel: etlp.heave}, column: min,
     scale: -1, variants: "storm-*"}
  - {name: pitch_mean, label: Pitch mean, unit: deg, from: statistics.csv, select: {channel: etlp.pitch}, column: mean,
     variants: "storm-*"}
  - {name: pitch_rms, label: Pitch RMS, unit: deg, from: statistics.csv, select: {channel: etlp.pitch}, column: std,
     variants: "storm-*"}
  - {name: pitch_max, label: Pitch max, unit: deg, from: statistics.csv, select: {channel: etlp.pitch}, column: max,
     variants: "storm-*"}
  - {name: pitch_min, label: Pitch min, unit: deg, from: statistics.csv, select: {channel: etlp.pitch}, column: min,
     variants: "storm-*"}
  - {name: surge_mean, label: Offset mean, unit: m, from: statistics.csv, select: {channel: etlp.surge}, column: mean,
     variants: "storm-*"}
  - {name: t1_max, label: Tendon1 top tension max, unit: kN, from: statistics.csv, select: {channel: tendon1.tension_b},
     column: max, scale: 0.001, precision: 5, variants: "storm-*"}
  - {name: t7_max, label: Tendon7 top tension max, unit: kN, from: statistics.csv, select: {channel: tendon7.tension_b},
     column: max, scale: 0.001, precision: 5, variants: "storm-*"}
  - {name: t8_top_min, label: Tendon8 top tension min, unit: kN, from: statistics.csv,
     select: {channel: tendon8.tension_at_1}, column: min, scale: 0.001, precision: 5, variants: "storm-*-unlatch*_tr"}
  - {name: t8_top_max, label: Tendon8 top tension max, unit: kN, from: statistics.csv,
     select: {channel: tendon8.tension_at_1}, column: max, scale: 0.001, precision: 5, variants: "storm-*-unlatch*_tr"}
  - {name: t8_top_last, label: Tendon8 top tension at the end, unit: kN, from: timeseries.csv, column: tendon8.tension_at_1,
     reduce: last, scale: 0.001, precision: 5, variants: "storm-*-unlatch*_tr"}
  - {name: t8_bottom_min, label: Tendon8 bottom tension min, unit: kN, from: statistics.csv,
     select: {channel: tendon8.tension_at_0}, column: min, scale: 0.001, precision: 5,
     variants: ["storm-*-intact", "storm-*-break*"]}
  - {name: recoil_min, label: Top tension min after the unlatch, unit: kN, from: statistics.csv,
     select: {channel: tendon8.tension_at_1}, column: min, scale: 0.001, precision: 5, variants: "recoil-*"}
  - {name: recoil_bottom, label: Bottom tension at the unlatch, unit: kN, from: events.csv, column: tension_N,
     reduce: first, scale: 0.001, precision: 5, variants: "recoil-*"}
  - {name: event_time, label: First event time, unit: s, from: events.csv, column: time_s, reduce: first,
     variants: "storm-*_tr"}
  - {name: event_tension, label: Tension at the first event, unit: kN, from: events.csv, column: tension_N,
     reduce: first, scale: 0.001, precision: 5, variants: "storm-*_tr"}

tables:
  - name: decay
    title: "Natural periods and damping, intact and one / two tendons missing (table 5.6: 182.05 / 4.01 / 4.32 s intact)"
    quantities: [tn_surge, tn_heave, tn_pitch, zeta_surge, zeta_heave, zeta_pitch]
    variants: "decay-*"
    reference: decay-intact
    difference_decimals: 2
  - name: offset_curve
    title: "Static in-line offset and set-down under a horizontal load at 45 deg, at 20 MN and at the largest load (4e+07 N) (fig. 5.5)"
    quantities: [offset_20, setdown_20, offset_fmax, setdown_fmax, pitch_fmax, t1_fmax]
    variants: "offset-*"
  - name: motions
    title: "Heave and in-line pitch statistics per hurricane and case (figs. 5.13-5.18), % vs the intact storm"
    quantities: [surge_mean, heave_mean, heave_rms, setdown_max, pitch_mean, pitch_rms, pitch_max, pitch_min]
    variants: "storm-*"
    reference: "storm-{hurricane}-intact"
  - name: neighbour_tension
    title: "Neighbouring-tendon maximum top tension (figs. 5.24-5.27): % vs intact; transient overshoot = transient minus non-transient %"
    quantities: [t1_max, t7_max]
    variants: "storm-*"
    reference: "storm-{hurricane}-intact"
  - name: unlatched_tendon
    title: "Unlatched tendon8: top tension after the unlatch (fig. 5.20; negative = compression at the top connector)"
    quantities: [event_time, event_tension, t8_top_min, t8_top_max, t8_top_last]
    variants: "storm-*-unlatch*_tr"
  - name: down_wave_bottom
    title: "Down-wave tendon8 bottom tension minimum, fixed bottom (figs. 5.28-5.29; negative = a down-stroke would start)"
    quantities: [t8_bottom_min]
    variants: ["storm-*-intact", "storm-*-break*"]
    reference: "storm-{hurricane}-intact"
  - name: recoil
    title: "Unlatch recoil at the top of tendon8, calm water, mesh and dt refined (fig. 5.20; d'Alembert estimate 2 w L - T0 = -8,594 kN)"
    quantities: [recoil_bottom, recoil_min]
    variants: "recoil-*"
  - name: events
    title: "Event instants of the transient variants (first event)"
    quantities: [event_time, event_tension]
    variants: "storm-*_tr"

figures:
  - {name: offset_curve, title: "In-line offset vs horizontal load, 45 deg (fig. 5.5)", from: offset_curve.csv,
     x: force_N, x_scale: 1.0e-6, y: offset_m, variants: "offset-*", xlabel: "Horizontal load [MN]",
     ylabel: "Offset [m]"}
  - {name: setdown_curve, title: "Set-down vs horizontal load, 45 deg (fig. 5.5)", from: offset_curve.csv,
     x: force_N, x_scale: 1.0e-6, y: set_down_m, variants: "offset-*", xlabel: "Horizontal load [MN]",
     ylabel: "Set-down [m]"}
  - {name: decay_periods, type: bar, title: "Heave and pitch natural periods (table 5.6)", quantities: [tn_heave, tn_pitch],
     variants: "decay-*", ylabel: "Period [s]", y_range: [0, 6]}
  - {name: heave_rms_bar, type: bar, title: "Heave RMS per hurricane and case (fig. 5.15a)", quantities: [heave_rms],
     variants: "storm-*", ylabel: "Heave RMS [m]"}
  - {name: setdown_bar, type: bar, title: "Maximum set-down per hurricane and case (figs. 5.15b, 5.17)",
     quantities: [setdown_max], variants: "storm-*", ylabel: "Set-down [m]"}
  - {name: pitch_bar, type: bar, title: "In-line pitch RMS and maximum per hurricane and case (figs. 5.16, 5.18)",
     quantities: [pitch_rms, pitch_max], variants: "storm-*", ylabel: "Pitch [deg]"}
  - {name: neighbour_bar, type: bar, title: "Neighbouring-tendon maximum top tension (figs. 5.24-5.27)",
     quantities: [t1_max, t7_max], variants: "storm-*", ylabel: "Tension [kN]"}
  - {name: t1_break1_1000yr, title: "Tendon1 top tension, tendon2 broken at the top, 1000yr (fig. 5.19)", from: timeseries.csv,
     x: time, y: tendon1.tension_b, y_scale: 0.001, variants: ["storm-1000yr-intact", "storm-1000yr-break1_*"],
     xlabel: "Time [s]", ylabel: "Top tension [kN]", x_range: [-35, 30]}
  - {name: t8_unlatch_1000yr, title: "Top tension of the unlatched tendon8, 1000yr (fig. 5.20)", from: timeseries.csv,
     x: time, y: tendon8.tension_at_1, y_scale: 0.001, variants: "storm-1000yr-unlatch*_tr", xlabel: "Time [s]",
     ylabel: "Top tension [kN]", markers: [{y: 0, label: "compression below"}]}
  - {name: t7_unlatch_1000yr, title: "Tendon7 top tension, tendon8 unlatched, 1000yr (figs. 5.22-5.23)", from: timeseries.csv,
     x: time, y: tendon7.tension_b, y_scale: 0.001, variants: ["storm-1000yr-intact", "storm-1000yr-unlatch*"],
     xlabel: "Time [s]", ylabel: "Top tension [kN]", x_range: [-35, 30]}
  - {name: t8_bottom_1000yr, title: "Bottom tension of tendon8 (down-wave), fixed bottom, 1000yr (fig. 5.28)", from: timeseries.csv,
     x: time, y: tendon8.tension_at_0, y_scale: 0.001, variants: ["storm-1000yr-intact", "storm-1000yr-break*"],
     xlabel: "Time [s]", ylabel: "Bottom tension [kN]", markers: [{y: 0, label: "zero tension"}]}
  - {name: t8_stroke_1000yr, title: "Down-stroke of the tendon8 bottom connector, 1000yr (figs. 5.30-5.31)", from: timeseries.csv,
     x: time, y: event.tendon8.unlatch.stroke, variants: "storm-1000yr-unlatch*_tr", xlabel: "Time [s]",
     ylabel: "Stroke [m]", markers: [{y: 1.016, label: "retaining pins 1.016 m"}]}
  - {name: recoil_top, title: "Top tension of tendon8 after its unlatch at 0.5 s, calm water (fig. 5.20 recoil)",
     from: timeseries.csv, x: time, y: tendon8.tension_at_1, y_scale: 0.001, variants: "recoil-*", xlabel: "Time [s]",
     ylabel: "Top tension [kN]", markers: [{y: -8594, label: "2 w L - T0"}, {y: 3684, label: "wet weight w L"}]}
  - {name: pitch_break1_1000yr, title: "In-line pitch, tendon2 broken at the top, 1000yr (fig. 5.13)", from: timeseries.csv,
     x: time, y: etlp.pitch, variants: ["storm-1000yr-intact", "storm-1000yr-break1_*"], xlabel: "Time [s]",
     ylabel: "Pitch [deg]"}
  - {name: pitch_unlatch1_1000yr, title: "In-line pitch, tendon8 unlatched at the bottom, 1000yr (fig. 5.14)", from: timeseries.csv,
     x: time, y: etlp.pitch, variants: ["storm-1000yr-intact", "storm-1000yr-unlatch1_*"], xlabel: "Time [s]",
     ylabel: "Pitch [deg]"}
