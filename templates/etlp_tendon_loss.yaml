# tool: coral-sim
# CORAL template: the extended TLP (ETLP) of Yang (2009), chapter 5 (tables 5.1-5.6), for the
# tendon-loss study (templates/studies/tendon_loss.yaml, doc/drafts/tendon-loss-study.md):
# hull from the coral-hydro database data/etlp (templates/hydro_etlp.yaml), 12 FE tendons (three per
# corner on the pontoon extensions), risers as their top tension, 10/100/1000-year hurricanes of
# table 5.5 at 45 deg to the hull.
# The run is SHORT (analysis.time.duration 20 s) so that tests/cli/templates.sh runs it in seconds;
# the study sets the storm length, the events and the sea state per variant:
#   coral-sim templates/etlp_tendon_loss.yaml -o out/etlp --set analysis.time.duration=1200
#   coral-decay templates/etlp_tendon_loss.yaml -o out/etlp_decay          # table 5.6
#   coral-static templates/etlp_tendon_loss.yaml --moored --offset-direction 0 --max-force 4.5e7 --steps 9 -o out/off
# Frames. The hull is turned by yaw = -45 deg and the sea comes along +x (heading 0): the waves meet
# the hull at 45 deg as in sec. 5.5, the inertial x axis is the in-line direction, so the channels
# etlp.surge and etlp.pitch ARE the in-line offset and the in-line pitch of figs. 5.13-5.18, and
# `coral-static --offset-direction 0` is the 45-deg offset curve of fig. 5.5 (C5-12).
# Tendons (C5-11): numbered counter-clockwise in the hull frame from the south-west corner, three
# per corner, the middle one on the diagonal: up-wave corner (hull SW, inertial -x) tendon1..3,
# down-wave corner (hull NE, inertial +x) tendon7..9; tendon2 is the up-wave tendon that breaks,
# tendon8 the down-wave one that unlatches, tendon1 / tendon7 their neighbours, tendon3 / tendon9 the
# second ones (sec. 5.5). Porches 66 m from the centre on the diagonals (pontoon-extension tips
# at 70.1 m), the side tendons 3.5 m either side; porch depth 24.1 m below MWL (C5-6); anchors
# straight below the porches at the mudline, z = -1127.7 m.
# Data reconciliation (doc/case-studies.md, chapter 5):
#   C5-3/C5-13 tendon EA: NOT the 6,329.8 kN of table 5.2; EA tuned so that coral-decay's heave
#              period of the intact ETLP is 4.01 s (table 5.6) with the database's own added mass;
#              the value below is the tuned one (the study's decay-intact variant reports it).
#   C5-4       wet weight 340.5 kg/m of table 5.2; dry mass 1,013.1 kg/m of a sealed 0.914 m pipe
#              (displaced area 0.6561 m^2, 672.5 kg/m of buoyancy) - the 3,330.7 of the table is not used.
#   C5-9       weights: hull 63,659 st (57,750 t), tendons 21,528 st at the top (15.96 MN per tendon),
#              TTRs 4,830 st (42.97 MN); buoyancy = the displacement of table 5.1, 90,017 st, through
#              hst_includes_weight.mass (the generated hull displaces 2.3 % less, hydro_etlp.yaml E4).
#   C5-10      risers (12 TTRs + drilling riser) as their constant top tension at the tensioner deck
#              (external_force); their stiffness, mass and drag are left out (no tensioner data in ch. 5).
#   C5-5       hull geometry: hydro_etlp.yaml E1-E4 (assumed; none is in the dissertation).
#   C5-7       wind: 7,282.9 m^2 (C_s C_h A), centre of pressure 44.2 m above MWL, NPD spectrum.
coral: 1
name: etlp-tendon-loss
environment:
  water_depth: 1127.7           # [m] table 5.1
  water_density: 1025           # [kg/m^3]
  gravity: 9.80665              # [m/s^2]
  air_density: 1.225            # [kg/m^3]
  sea_states:                   # table 5.5 (post-Katrina central GoM); waves, wind, current collinear
    - name: calm                # still water (statics, offset curves)
      waves: {spectrum: none}
    - name: 10yr
      waves: {spectrum: jonswap, hs: 10.0, tp: 13.0, gamma: 2.2, heading_deg: 0}
      wind: {spectrum: npd, speed: 33.0, reference_height: 10, heading_deg: 0}     # [m/s] 1-h mean at 10 m
      current:
        heading_deg: 0
        profile: [[0.0, 1.32], [34.99, 0.99], [69.31, 0.0], [1127.7, 0.0]]         # [depth m, speed m/s]
    - name: 100yr
      waves: {spectrum: jonswap, hs: 15.01, tp: 15.1, gamma: 2.2, heading_deg: 0}
      wind: {spectrum: npd, speed: 48.0, reference_height: 10, heading_deg: 0}
      current:
        heading_deg: 0
        profile: [[0.0, 1.80], [49.98, 1.35], [100.79, 0.0], [1127.7, 0.0]]
    - name: 1000yr
      waves: {spectrum: jonswap, hs: 18.81, tp: 16.95, gamma: 2.2, heading_deg: 0}
      wind: {spectrum: npd, speed: 60.0, reference_height: 10, heading_deg: 0}
      current:
        heading_deg: 0
        profile: [[0.0, 2.25], [63.0, 1.69], [126.0, 0.0], [1127.7, 0.0]]
bodies:
  - name: etlp
    position: [0, 0, 0]         # reference point: MWL on the hull axis
    orientation_deg: [0, 0, -45]   # C5-12: the hull diagonal along the waves (45 deg heading in the hull frame)
    mass: "57750 t"             # table 5.1 total weight 63,659 st (C5-9)
    centre_of_gravity: [0, 0, 15.5]        # [m] KG 48.1 m above the keel, draft 32.6 m
    radii_of_gyration: [47.8, 47.8, 37.0]  # [m] C5-16: roll/pitch radius tuned to the 4.32 s pitch period of
                                #   table 5.6 (35 m in hydro_etlp.yaml gives 3.65 s); yaw assumed
    hydrodynamics:
      wamit:
        path: ../data/etlp/etlp # generated by coral-hydro (data/etlp/README.md)
        ulen: 1.0
        hst_includes_weight: {mass: "81662.07 t", cog: [0, 0, 0]}   # C5-9: buoyancy = 90,017 st; the .hst has
                                #   no weight term (cog z = 0 removes nothing), CORAL adds the hull's own
    external_force: {force: [0, 0, -4.2970e7], point: [0, 0, 0]}   # C5-10: TTR top tension 4,830 st [N],
                                #   constant, on the axis at the MWL reference point (the study's offset-curve
                                #   variants add their horizontal load here, so it acts at the MWL)
    linear_damping:             # C5-19: added so that coral-decay gives table 5.6's heave 5.2 % and pitch 3.6 %
      - [0, 0, 0, 0, 0, 0]      #   (without it 0.8 % and 0.9 %: strip-theory radiation + Morison drag only);
      - [0, 0, 0, 0, 0, 0]      #   B = 2 zeta_add (M + A) omega_n [N s/m, N m s/rad]; surge/sway/yaw not added
      - [0, 0, 1.275e7, 0, 0, 0]
      - [0, 0, 0, 1.716e10, 0, 0]
      - [0, 0, 0, 0, 1.716e10, 0]
      - [0, 0, 0, 0, 0, 0]
    morison_members:            # drag only (the database carries inertia): current and viscous damping; C_d of sec. 5.3
      - {name: column_ne, end_a: [30.5, 30.5, 20.0], end_b: [30.5, 30.5, -32.6], diameter: 24.0, cd: 1.0, loads: drag, elements: 8}
      - {name: column_nw, end_a: [-30.5, 30.5, 20.0], end_b: [-30.5, 30.5, -32.6], diameter: 24.0, cd: 1.0, loads: drag, elements: 8}
      - {name: column_sw, end_a: [-30.5, -30.5, 20.0], end_b: [-30.5, -30.5, -32.6], diameter: 24.0, cd: 1.0, loads: drag, elements: 8}
      - {name: column_se, end_a: [30.5, -30.5, 20.0], end_b: [30.5, -30.5, -32.6], diameter: 24.0, cd: 1.0, loads: drag, elements: 8}
      - {name: pontoon_n, end_a: [-18.5, 30.5, -28.1], end_b: [18.5, 30.5, -28.1], width: 10.5, height: 9.0, cd: 0.77, loads: drag, elements: 6}
      - {name: pontoon_s, end_a: [-18.5, -30.5, -28.1], end_b: [18.5, -30.5, -28.1], width: 10.5, height: 9.0, cd: 0.77, loads: drag, elements: 6}
      - {name: pontoon_e, end_a: [30.5, -18.5, -28.1], end_b: [30.5, 18.5, -28.1], width: 10.5, height: 9.0, cd: 0.77, loads: drag, elements: 6}
      - {name: pontoon_w, end_a: [-30.5, -18.5, -28.1], end_b: [-30.5, 18.5, -28.1], width: 10.5, height: 9.0, cd: 0.77, loads: drag, elements: 6}
      - {name: extension_ne, end_a: [38.985, 38.985, -28.1], end_b: [49.592, 49.592, -28.1], width: 9.0, height: 9.0, cd: 0.77, loads: drag, elements: 3}
      - {name: extension_nw, end_a: [-38.985, 38.985, -28.1], end_b: [-49.592, 49.592, -28.1], width: 9.0, height: 9.0, cd: 0.77, loads: drag, elements: 3}
      - {name: extension_sw, end_a: [-38.985, -38.985, -28.1], end_b: [-49.592, -49.592, -28.1], width: 9.0, height: 9.0, cd: 0.77, loads: drag, elements: 3}
      - {name: extension_se, end_a: [38.985, -38.985, -28.1], end_b: [49.592, -49.592, -28.1], width: 9.0, height: 9.0, cd: 0.77, loads: drag, elements: 3}
    wind_areas:                 # C5-7: force coefficient 7,282.9 m^2, centre of pressure 44.2 m above MWL
      - {area: 7282.9, cs: 1.0, ch: 1.0, centre: [0, 0, 44.2]}
line_types:
  - name: tendon                # C5-4: 0.914 m (36 in) sealed pipe, wet weight 340.5 kg/m (table 5.2)
    diameter: 0.914             # [m] drag diameter
    mass_per_length: 1013.1     # [kg/m] dry mass (C5-4)
    displaced_area: 0.6561      # [m^2] -> wet weight (1013.1 - 672.5) kg/m x g = 3,340 N/m
    ea: 1.92e10                   # [N] C5-13: tuned to the 4.01 s heave period (table 5.2's 6,329.8 kN is not used)
    ei: 2.07e9                  # [N m^2] 0.914 m x 38 mm steel wall
    mbl: 6.0e7                  # [N] assumed (not in the dissertation; events here are by time/window)
    cd: 1.0                     # sec. 5.3
    ca: 1.0
lines:                          # unstretched length for 15.96 MN at the top and the wet weight:
                                # 1,103.6 m porch-to-anchor when stretched (C5-6)
  - name: tendon1
    segments: [{type: tendon, length: 1102.7891, elements: 12}]
    end_a: {anchor: [-66.000, 3.500, -1127.7]}
    end_b: {body: etlp, point: [-49.144, -44.194, -24.1]}   # hull frame
    seabed: {stiffness: 1.0e5, damping: 1.0e3}
  - name: tendon2
    segments: [{type: tendon, length: 1102.7891, elements: 12}]
    end_a: {anchor: [-66.000, 0.000, -1127.7]}
    end_b: {body: etlp, point: [-46.669, -46.669, -24.1]}   # hull frame
    seabed: {stiffness: 1.0e5, damping: 1.0e3}
  - name: tendon3
    segments: [{type: tendon, length: 1102.7891, elements: 12}]
    end_a: {anchor: [-66.000, -3.500, -1127.7]}
    end_b: {body: etlp, point: [-44.194, -49.144, -24.1]}   # hull frame
    seabed: {stiffness: 1.0e5, damping: 1.0e3}
  - name: tendon4
    segments: [{type: tendon, length: 1102.7891, elements: 12}]
    end_a: {anchor: [-3.500, -66.000, -1127.7]}
    end_b: {body: etlp, point: [44.194, -49.144, -24.1]}   # hull frame
    seabed: {stiffness: 1.0e5, damping: 1.0e3}
  - name: tendon5
    segments: [{type: tendon, length: 1102.7891, elements: 12}]
    end_a: {anchor: [-0.000, -66.000, -1127.7]}
    end_b: {body: etlp, point: [46.669, -46.669, -24.1]}   # hull frame
    seabed: {stiffness: 1.0e5, damping: 1.0e3}
  - name: tendon6
    segments: [{type: tendon, length: 1102.7891, elements: 12}]
    end_a: {anchor: [3.500, -66.000, -1127.7]}
    end_b: {body: etlp, point: [49.144, -44.194, -24.1]}   # hull frame
    seabed: {stiffness: 1.0e5, damping: 1.0e3}
  - name: tendon7
    segments: [{type: tendon, length: 1102.7891, elements: 12}]
    end_a: {anchor: [66.000, -3.500, -1127.7]}
    end_b: {body: etlp, point: [49.144, 44.194, -24.1]}   # hull frame
    seabed: {stiffness: 1.0e5, damping: 1.0e3}
  - name: tendon8
    segments: [{type: tendon, length: 1102.7891, elements: 12}]
    end_a: {anchor: [66.000, 0.000, -1127.7]}
    end_b: {body: etlp, point: [46.669, 46.669, -24.1]}   # hull frame
    seabed: {stiffness: 1.0e5, damping: 1.0e3}
    outputs: {tension_at: [0.0, 1.0]}   # SIGNED bottom / top effective tension (tension_a/_b are magnitudes, C5-18)
  - name: tendon9
    segments: [{type: tendon, length: 1102.7891, elements: 12}]
    end_a: {anchor: [66.000, 3.500, -1127.7]}
    end_b: {body: etlp, point: [44.194, 49.144, -24.1]}   # hull frame
    seabed: {stiffness: 1.0e5, damping: 1.0e3}
    outputs: {tension_at: [0.0, 1.0]}   # SIGNED bottom / top effective tension (tension_a/_b are magnitudes, C5-18)
  - name: tendon10
    segments: [{type: tendon, length: 1102.7891, elements: 12}]
    end_a: {anchor: [3.500, 66.000, -1127.7]}
    end_b: {body: etlp, point: [-44.194, 49.144, -24.1]}   # hull frame
    seabed: {stiffness: 1.0e5, damping: 1.0e3}
  - name: tendon11
    segments: [{type: tendon, length: 1102.7891, elements: 12}]
    end_a: {anchor: [0.000, 66.000, -1127.7]}
    end_b: {body: etlp, point: [-46.669, 46.669, -24.1]}   # hull frame
    seabed: {stiffness: 1.0e5, damping: 1.0e3}
  - name: tendon12
    segments: [{type: tendon, length: 1102.7891, elements: 12}]
    end_a: {anchor: [-3.500, 66.000, -1127.7]}
    end_b: {body: etlp, point: [-49.144, 44.194, -24.1]}   # hull frame
    seabed: {stiffness: 1.0e5, damping: 1.0e3}
analysis:
  time:
    sea_state: 100yr
    duration: 20                # [s] SHORT for the template test (study: 600-1200 s; design: 10800)
    dt: 0.1                     # [s] 40 steps per heave period (4 s)
    ramp: 10                    # [s] (study: 100)
    seed: 1
    wave_grid: {omega_min: 0.2, omega_max: 2.5, method: equal-energy, n: 100}
  simulation:
    initial: static
    radiation: convolution
    second_order: newman        # mean and slow drift from the database's .9 (columns only)
    output_interval: 0.1        # [s]
    line_axial_damping: 0.5     # Kelvin-Voigt ratio of one element's axial mode (settles the recoil)
  decay:                        # table 5.6 (coral-decay); calm water, from the static equilibrium
    tests:
      # static force / moment held during the static solve and released at t = 0 (a `displacement`
      # start fails on this case: C5-15)
      - {body: etlp, dof: heave, force: 3.0e7, duration: 60, dt: 0.05}      # [N] ~0.13 m
      - {body: etlp, dof: pitch, force: 2.0e9, duration: 60, dt: 0.05}      # [N m] ~0.25 deg
      - {body: etlp, dof: surge, force: 1.0e6, duration: 800, dt: 0.5}      # [N] ~6 m
