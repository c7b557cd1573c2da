# tool: coral-hydro
# CORAL template (coral-hydro input): the dry-tree semisubmersible and the truss during truss mating,
# Yang (2009) chapter 7 (tables 7.1-7.2), as two bodies in one database (data/semi_truss/), truss at
# position 1 (draft 390.8 ft). Positions 2 and 3 raise the truss body (data/semi_truss_pos2, _pos3):
#   coral-hydro templates/hydro_semi_truss.yaml -o data/semi_truss --prefix semi_truss --digits 8 --heading-step 30
#   coral-hydro templates/hydro_semi_truss.yaml -o data/semi_truss_pos2 --prefix semi_truss --digits 8 \
#       --heading-step 30 --set "bodies[1].position=[0, 0, 4.81584]"       # draft 375.0 ft
#   coral-hydro templates/hydro_semi_truss.yaml -o data/semi_truss_pos3 --prefix semi_truss --digits 8 \
#       --heading-step 30 --set "bodies[1].position=[0, 0, 14.72184]"      # draft 342.5 ft
# From sec. 7.3: semisubmersible at a constant 40.0 ft (12.19 m) draft with 2.0 ft (0.61 m) freeboard
# to the top of the pontoons (the columns stand clear of the water: C7-1); truss legs of 7 ft (2.13 m)
# diameter; truss 410 ft long (C7-3), drafts 390.8 / 375.0 / 342.5 ft.
# The dissertation gives no plan dimensions (C7-2). Assumptions (doc/case-studies.md C7-5):
#   S1 the pontoon deck as FOUR FLOATING SHORT COLUMNS of 34 m diameter (keel -12.19 m, top +0.61 m) at
#      (+-34, +-26) m: waterplane 3,631.7 m^2, displacement 44,270.2 m^3; rectangular (68 m x 52 m
#      centres) so that the heave response depends on the heading (sec. 7.4: "asymmetric shape").
#      Short columns (draft <= diameter) get coral-hydro's truncated-cylinder eigenfunction solution
#      (excitation, added mass, Haskind damping). Rejected layouts (C7-6): the earlier four
#      rectangular vertical blocks 80 m x 14 m by strip theory gave a NEGATIVE semi added mass
#      (A11(inf) = -9.3e9 kg, A33 = -5.7e7 kg) and zero heave damping; eight 24 m short columns 4 m
#      apart gave A33 = -1e7 kg at 6 s (interference terms of the Haskind damping carried into
#      A by Kramers-Kronig) and a heave resonance at 6.3 s, on the wave peak;
#   S2 the columns above the pontoons are out of the water at this draft and are left out;
#   S3 truss: four legs D 2.13 m at (+-10.1, +-10.1) m from the truss top (+5.85 m at position 1,
#      dtop 19.2 ft) to the soft tank, three heave plates 28.6 m x 28.6 m (654 m^2 net of a 12.8 m
#      well; C_a,p 2.5 as the seed spar) at -50, -75 and -100 m, soft tank 28.6 x 28.6 x 12.2 m at the
#      bottom (keel -119.1 m) with its plate; displacement 9,504.8 m^3 (legs 1,523.7, tank 7,981.2);
#   S4 the truss centre lies under the semi centre (0, 0), in the well between the four columns;
#   S5 NO HYDRODYNAMIC INTERACTION between the bodies (coral-hydro has none): the dissertation's
#      multibody WAMIT run coupled them (C7-7).
coral: 1
name: semi_truss
environment:
  water_depth: 914.4            # [m]
  water_density: 1025           # [kg/m^3]
  gravity: 9.80665              # [m/s^2]
bodies:
  - name: semi
    position: [0, 0, 0]
    mass: "45377 t"             # rho x displacement (not used by coral-hydro)
    centre_of_gravity: [0, 0, 10.0]
    radii_of_gyration: [30.0, 26.0, 34.0]
    morison_members:            # S1: four floating short columns (the pontoon corners), 68 m x 52 m centres
      - {name: pon_ne, end_a: [34.0, 26.0, 0.61], end_b: [34.0, 26.0, -12.19], diameter: 34.0}
      - {name: pon_nw, end_a: [-34.0, 26.0, 0.61], end_b: [-34.0, 26.0, -12.19], diameter: 34.0}
      - {name: pon_sw, end_a: [-34.0, -26.0, 0.61], end_b: [-34.0, -26.0, -12.19], diameter: 34.0}
      - {name: pon_se, end_a: [34.0, -26.0, 0.61], end_b: [34.0, -26.0, -12.19], diameter: 34.0}
  - name: truss
    position: [0, 0, 0]         # position 1; positions 2 and 3: --set bodies[1].position (header)
    mass: "9906 t"              # not used by coral-hydro (coral-sim case: templates/semi_truss_mating.yaml)
    centre_of_gravity: [0, 0, -106.0]
    radii_of_gyration: [25.0, 25.0, 12.0]
    morison_members:
      - {name: leg1, end_a: [10.1, 10.1, 5.85], end_b: [10.1, 10.1, -106.9], diameter: 2.13}
      - {name: leg2, end_a: [-10.1, 10.1, 5.85], end_b: [-10.1, 10.1, -106.9], diameter: 2.13}
      - {name: leg3, end_a: [-10.1, -10.1, 5.85], end_b: [-10.1, -10.1, -106.9], diameter: 2.13}
      - {name: leg4, end_a: [10.1, -10.1, 5.85], end_b: [10.1, -10.1, -106.9], diameter: 2.13}
      - {name: plate1, end_a: [0, 0, -49.7], end_b: [0, 0, -50.0], diameter: 1.0, buoyancy: false,
         end_plate: {area: 654.2, ca: 2.5}}
      - {name: plate2, end_a: [0, 0, -74.7], end_b: [0, 0, -75.0], diameter: 1.0, buoyancy: false,
         end_plate: {area: 654.2, ca: 2.5}}
      - {name: plate3, end_a: [0, 0, -99.7], end_b: [0, 0, -100.0], diameter: 1.0, buoyancy: false,
         end_plate: {area: 654.2, ca: 2.5}}
      - {name: soft_tank, end_a: [0, 0, -106.9], end_b: [0, 0, -119.1], width: 28.6, height: 28.6, inner_diameter: 14.44,
         end_plate: {area: 654.2, ca: 2.5}}
analysis:
  frequency:
    omega: {min: 0.02, max: 2.0, n: 100}    # [rad/s]
    headings_deg: [0, 45, 90]
