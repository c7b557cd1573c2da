# tool: coral-sim
# CORAL template: truss mating of Yang (2009), chapter 7 (sec. 7.3-7.4, tables 7.1-7.2, figs. 7.1-7.10):
# the dry-tree semisubmersible and the truss as two floating bodies, the truss hung from the semi on four
# lifting lines (tension-only, EA/L), eight gapped fenders (1 ft gap, K_c = 1000 kips/ft, friction) acting
# on the leg tops, and the four truss legs above the top bracing as 3-D FE frame members (10 elements each).
# This file is truss POSITION 1 (draft 390.8 ft, dtop 19.2 ft), 0 deg, Hs 4 ft, 1 kt current, and a SHORT
# run (analysis.time.duration 60 s) so that tests/cli/templates.sh runs it in seconds. The study
# templates/studies/truss_mating.yaml sets position, heading and Hs (27 variants) and the duration.
#   coral-sim templates/semi_truss_mating.yaml -o out/mating --set analysis.time.duration=3600
# Data choices (doc/case-studies.md, chapter 7: C7-1 .. C7-12):
#   semi     data/semi_truss body 1 (templates/hydro_semi_truss.yaml: the pontoon deck as four floating
#            34 m short columns at (+-34, +-26) m, 40 ft draft, water plane 3,631.7 m^2; C7-1, C7-5, C7-6).
#            Buoyancy rho V = 45,376.9 t; mass = buoyancy - the four lines' static pull 4 x 90 kips
#            (C7-8): 45,213.7 t, CoG 10 m above the water line, radii of gyration assumed (C7-2). No hydrodynamic
#            interaction with the truss (C7-7). Station keeping (not in the dissertation, needed against
#            the 1 kt current): linear springs 2e5 N/m in surge/sway, 3.2e8 N m/rad in yaw, ~20 % critical dampers (C7-9).
#   truss    data/semi_truss body 2 (position 1; positions 2/3: data/semi_truss_pos2/_pos3, body raised by
#            4.816 m / 14.722 m). Buoyancy rho V = 9,742.4 t. Dry mass fixed for all positions (ballast
#            unchanged while lifting, so the pull grows with the lost leg buoyancy, sec. 7.4): 9,905.7 t in
#            all, of which 4 x 10 t sit in the leg-top bodies: 9,865.7 t here. CoG -106 m (ballast in the
#            soft tank), radii assumed (C7-2). Morison drag on legs, plates and soft tank (current, heave
#            damping); inertia and radiation from the database.
#   leg tops legN_top: the top of each truss leg as a dry rigid body of 10 t (0.24 x the 40.1 t of the
#            80 ft leg above the bracing: the effective tip mass of a uniform cantilever), joined to the
#            truss at the top bracing (80 ft below the leg top) by a beam: 7 ft x 1.25 in tube, EI =
#            5.50e7 kips ft^2 as sec. 7.4 (E = 196.3 GPa), 10 elements; tip stiffness 3EI/L^3 = 322 kips/ft
#            as the dissertation states (C7-10). The lines and fenders act on these bodies.
#   lines    lift1..lift4 from sheaves 95 ft above the water line over each leg (C7-11: the final
#            position then has 27.5 ft of line, the 20-30 ft sec. 7.4 recommends) to the leg tops;
#            EA 2,700 kips (table 7.1); paid-out length so that each line carries 90 kips at the static
#            equilibrium at position 1 (fig. 7.7's T0, C7-8): 22.359 m (rest distance 23.104 m).
#            Positions 2/3: 17.455 m / 7.781 m for 572.8 / 927.6 kN (the truss weight grows by the
#            lost leg buoyancy as it is lifted; the study sets the buoyancy of each position).
#   fenders  fender<N>x / fender<N>y on the outer x and y side of each leg top: gap 1.0 ft, K_c = 1,000
#            kips/ft (table 7.1, fig. 7.2), tangential Coulomb mu = 0.1 (assumed, C7-12), no damping,
#            friction regularised over 0.05 m/s: with the default 0.01 m/s the Newton iterations stall
#            when a leg top slides on two fenders at once (45 deg; see doc/drafts/truss-mating-study.md).
#   sea      JONSWAP gamma 2.0, Tp 6.0 s, Hs 4/5/6 ft (sec. 7.3), uniform 1.0 kt current collinear
#            with the waves; the study sets the heading of waves and current (0/45/90 deg).
# Units: plain numbers are SI; strings may carry units.
coral: 1
name: semi-truss-mating
environment:
  water_depth: 914.4            # [m]
  water_density: 1025           # [kg/m^3]
  gravity: 9.80665              # [m/s^2]
  sea_states:                   # sec. 7.3; the study sets heading_deg of waves and current
    - name: hs4
      waves: {spectrum: jonswap, hs: "4.0 ft", tp: 6.0, gamma: 2.0, heading_deg: 0}
      current: {heading_deg: 0, profile: [[0.0, "1.0 kn"], [914.4, "1.0 kn"]]}
    - name: hs5
      waves: {spectrum: jonswap, hs: "5.0 ft", tp: 6.0, gamma: 2.0, heading_deg: 0}
      current: {heading_deg: 0, profile: [[0.0, "1.0 kn"], [914.4, "1.0 kn"]]}
    - name: hs6
      waves: {spectrum: jonswap, hs: "6.0 ft", tp: 6.0, gamma: 2.0, heading_deg: 0}
      current: {heading_deg: 0, profile: [[0.0, "1.0 kn"], [914.4, "1.0 kn"]]}
bodies:
  - name: semi
    position: [0, 0, 0]         # reference point on the water line at the hull centre
    mass: "45213.7 t"           # C7-8: rho V 45,376.9 t - 4 x 90 kips / g
    centre_of_gravity: [0, 0, 10.0]        # [m] assumed (C7-2)
    radii_of_gyration: [30.0, 26.0, 34.0]  # [m] assumed (C7-2)
    hydrodynamics:
      wamit:
        path: ../data/semi_truss/semi_truss
        body_index: 1
        ulen: 1.0
        hst_includes_weight: {mass: "45376.95 t", cog: [0, 0, 0]}   # buoyancy rho V; no weight term in the .hst
    linear_stiffness:           # C7-9: station keeping, assumed [N/m, N m/rad]
      - [2.0e5, 0, 0, 0, 0, 0]
      - [0, 2.0e5, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 3.2e8]
    linear_damping:             # C7-9: about 20 % of critical of the station-keeping modes [N s/m, N m s/rad]
      - [1.3e6, 0, 0, 0, 0, 0]
      - [0, 1.3e6, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 1.5e9]
    morison_members:            # drag only (current, viscous damping: the columns' bottoms as plates); the database carries inertia
      - {name: pon_ne, end_a: [34.0, 26.0, 0.0], end_b: [34.0, 26.0, -12.19], diameter: 34.0, cd: 0.6, loads: drag, elements: 4, end_plate: {area: 907.9, cd: 1.0}}
      - {name: pon_nw, end_a: [-34.0, 26.0, 0.0], end_b: [-34.0, 26.0, -12.19], diameter: 34.0, cd: 0.6, loads: drag, elements: 4, end_plate: {area: 907.9, cd: 1.0}}
      - {name: pon_sw, end_a: [-34.0, -26.0, 0.0], end_b: [-34.0, -26.0, -12.19], diameter: 34.0, cd: 0.6, loads: drag, elements: 4, end_plate: {area: 907.9, cd: 1.0}}
      - {name: pon_se, end_a: [34.0, -26.0, 0.0], end_b: [34.0, -26.0, -12.19], diameter: 34.0, cd: 0.6, loads: drag, elements: 4, end_plate: {area: 907.9, cd: 1.0}}
  - name: truss
    position: [0, 0, 0]         # position 1; the study: [0, 0, 4.81584] (pos 2), [0, 0, 14.72184] (pos 3)
    mass: "9865.7 t"            # 9,905.7 t less the four 10 t leg-top bodies (C7-8, C7-10)
    centre_of_gravity: [0, 0, -106.0]      # [m] assumed: ballast in the soft tank (C7-2)
    radii_of_gyration: [25.0, 25.0, 12.0]  # [m] assumed (C7-2)
    hydrodynamics:
      wamit:
        path: ../data/semi_truss/semi_truss   # positions 2/3: ../data/semi_truss_pos2|3/semi_truss
        body_index: 2
        ulen: 1.0
        hst_includes_weight: {mass: "9742.44 t", cog: [0, 0, 0]}    # buoyancy rho V (legs + soft tank) at position 1;
                                #   positions 2/3: 9672.08 t / 9527.36 t (legs raised out of the water)
    morison_members:            # drag only
      - {name: leg1, end_a: [10.1, 10.1, 0.0], end_b: [10.1, 10.1, -106.9], diameter: 2.13, cd: 1.0, loads: drag, elements: 12}
      - {name: leg2, end_a: [-10.1, 10.1, 0.0], end_b: [-10.1, 10.1, -106.9], diameter: 2.13, cd: 1.0, loads: drag, elements: 12}
      - {name: leg3, end_a: [-10.1, -10.1, 0.0], end_b: [-10.1, -10.1, -106.9], diameter: 2.13, cd: 1.0, loads: drag, elements: 12}
      - {name: leg4, end_a: [10.1, -10.1, 0.0], end_b: [10.1, -10.1, -106.9], diameter: 2.13, cd: 1.0, loads: drag, elements: 12}
      - {name: plate1, end_a: [0, 0, -49.7], end_b: [0, 0, -50.0], diameter: 1.0, loads: drag, end_plate: {area: 654.2, cd: 2.0}}
      - {name: plate2, end_a: [0, 0, -74.7], end_b: [0, 0, -75.0], diameter: 1.0, loads: drag, end_plate: {area: 654.2, cd: 2.0}}
      - {name: plate3, end_a: [0, 0, -99.7], end_b: [0, 0, -100.0], diameter: 1.0, loads: drag, end_plate: {area: 654.2, cd: 2.0}}
      - {name: soft_tank, end_a: [0, 0, -106.9], end_b: [0, 0, -119.1], width: 28.6, height: 28.6, cd: 1.2, loads: drag, elements: 3,
         end_plate: {area: 654.2, cd: 2.0}}
  # leg tops (C7-10): dry bodies at the top of each leg, on the truss through the beams below
  - {name: leg1_top, position: [10.1, 10.1, 5.85216], mass: "10 t", centre_of_gravity: [0, 0, 0], radii_of_gyration: [1.0, 1.0, 1.0]}
  - {name: leg2_top, position: [-10.1, 10.1, 5.85216], mass: "10 t", centre_of_gravity: [0, 0, 0], radii_of_gyration: [1.0, 1.0, 1.0]}
  - {name: leg3_top, position: [-10.1, -10.1, 5.85216], mass: "10 t", centre_of_gravity: [0, 0, 0], radii_of_gyration: [1.0, 1.0, 1.0]}
  - {name: leg4_top, position: [10.1, -10.1, 5.85216], mass: "10 t", centre_of_gravity: [0, 0, 0], radii_of_gyration: [1.0, 1.0, 1.0]}
connectors:
  # connectors[0..3]: truss legs above the top bracing, 80 ft = 24.384 m, FE frame (C7-10)
  - {name: leg1_beam, type: beam, body_a: truss, point_a: [10.1, 10.1, -18.53184], body_b: leg1_top, point_b: [0, 0, 0],
     section: &leg {e: 1.9628e11, g: 7.549e10, area: 0.20965, iy: 0.11580, iz: 0.11580, j: 0.23160, fibre_y: 1.0668, fibre_z: 1.0668},
     elements: 10, damping_beta: 0.002}
  - {name: leg2_beam, type: beam, body_a: truss, point_a: [-10.1, 10.1, -18.53184], body_b: leg2_top, point_b: [0, 0, 0],
     section: *leg, elements: 10, damping_beta: 0.002}
  - {name: leg3_beam, type: beam, body_a: truss, point_a: [-10.1, -10.1, -18.53184], body_b: leg3_top, point_b: [0, 0, 0],
     section: *leg, elements: 10, damping_beta: 0.002}
  - {name: leg4_beam, type: beam, body_a: truss, point_a: [10.1, -10.1, -18.53184], body_b: leg4_top, point_b: [0, 0, 0],
     section: *leg, elements: 10, damping_beta: 0.002}
  # connectors[4..7]: lifting lines, semi sheave (95 ft) to leg top (table 7.1, C7-8, C7-11)
  - {name: lift1, type: lifting_line, body_a: semi, point_a: [10.1, 10.1, 28.956], body_b: leg1_top, point_b: [0, 0, 0],
     ea: "2700 kips", length: 22.35855}
  - {name: lift2, type: lifting_line, body_a: semi, point_a: [-10.1, 10.1, 28.956], body_b: leg2_top, point_b: [0, 0, 0],
     ea: "2700 kips", length: 22.35855}
  - {name: lift3, type: lifting_line, body_a: semi, point_a: [-10.1, -10.1, 28.956], body_b: leg3_top, point_b: [0, 0, 0],
     ea: "2700 kips", length: 22.35855}
  - {name: lift4, type: lifting_line, body_a: semi, point_a: [10.1, -10.1, 28.956], body_b: leg4_top, point_b: [0, 0, 0],
     ea: "2700 kips", length: 22.35855}
  # connectors[8..15]: fenders on the semi at the leg-top height, outer side of each leg (table 7.1, fig. 7.2);
  # normal from the semi towards the leg (leg moving along +normal opens the gap)
  - {name: fender1x, type: fender, body_a: semi, point_a: [10.1, 10.1, 5.85216], body_b: leg1_top, point_b: [0, 0, 0],
     normal: [-1, 0, 0], gap: "1.0 ft", stiffness: "1000 kips/ft", mu: 0.1, friction_width: 0.05}
  - {name: fender1y, type: fender, body_a: semi, point_a: [10.1, 10.1, 5.85216], body_b: leg1_top, point_b: [0, 0, 0],
     normal: [0, -1, 0], gap: "1.0 ft", stiffness: "1000 kips/ft", mu: 0.1, friction_width: 0.05}
  - {name: fender2x, type: fender, body_a: semi, point_a: [-10.1, 10.1, 5.85216], body_b: leg2_top, point_b: [0, 0, 0],
     normal: [1, 0, 0], gap: "1.0 ft", stiffness: "1000 kips/ft", mu: 0.1, friction_width: 0.05}
  - {name: fender2y, type: fender, body_a: semi, point_a: [-10.1, 10.1, 5.85216], body_b: leg2_top, point_b: [0, 0, 0],
     normal: [0, -1, 0], gap: "1.0 ft", stiffness: "1000 kips/ft", mu: 0.1, friction_width: 0.05}
  - {name: fender3x, type: fender, body_a: semi, point_a: [-10.1, -10.1, 5.85216], body_b: leg3_top, point_b: [0, 0, 0],
     normal: [1, 0, 0], gap: "1.0 ft", stiffness: "1000 kips/ft", mu: 0.1, friction_width: 0.05}
  - {name: fender3y, type: fender, body_a: semi, point_a: [-10.1, -10.1, 5.85216], body_b: leg3_top, point_b: [0, 0, 0],
     normal: [0, 1, 0], gap: "1.0 ft", stiffness: "1000 kips/ft", mu: 0.1, friction_width: 0.05}
  - {name: fender4x, type: fender, body_a: semi, point_a: [10.1, -10.1, 5.85216], body_b: leg4_top, point_b: [0, 0, 0],
     normal: [-1, 0, 0], gap: "1.0 ft", stiffness: "1000 kips/ft", mu: 0.1, friction_width: 0.05}
  - {name: fender4y, type: fender, body_a: semi, point_a: [10.1, -10.1, 5.85216], body_b: leg4_top, point_b: [0, 0, 0],
     normal: [0, 1, 0], gap: "1.0 ft", stiffness: "1000 kips/ft", mu: 0.1, friction_width: 0.05}
analysis:
  time:
    sea_state: hs4
    duration: 60                # [s] template test; the study: 600 (reduced) or 3600 (sec. 7.4's 1-hour runs)
    dt: 0.05                    # [s]
    ramp: 30                    # [s] half-cosine ramp; excluded from the statistics
    seed: 1                     # the same sea for every compared variant
    wave_grid: {omega_min: 0.5, omega_max: 2.5, method: equal-energy, n: 100}   # [rad/s] Tp 6 s: wp 1.05 rad/s
  simulation:
    initial: static             # static equilibrium of the six bodies, lines, beams and fenders
    max_iterations: 60          # Newton iterations per step (corner contacts at 45 deg need more than 25)
    radiation: convolution
    output_interval: 0.1        # [s]
    checkpoint_interval: 0
