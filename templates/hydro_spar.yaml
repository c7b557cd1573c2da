# tool: coral-hydro
# CORAL template (coral-hydro input): the truss spar of Yang (2009), chapter 4 (tables 4.1-4.3),
# the hull of templates/seed_spar.yaml, for the generated database in data/spar/.
#   coral-hydro templates/hydro_spar.yaml -o data/spar --prefix spar
# Geometry and its assumptions A1-A5 and A9 as in templates/seed_spar.yaml (hard tank 28.6 m x 68.9 m
# with a 14.44 m circular well, four 3 m truss legs, two 654 m^2 heave plates with C_a,p = 2.5 on the
# equivalent sphere, keel tank 28.6 x 28.6 x 12.2 m with its plate). Drag keys are ignored by coral-hydro.
# coral-hydro reads: environment (depth, density, gravity), bodies[].position and morison_members,
# analysis.frequency (omega grid, extra headings). Mass and inertia are required by the case format only.
coral: 1
name: spar
environment:
  water_depth: 914.4            # [m] 3,000 ft
  water_density: 1025           # [kg/m^3]
  gravity: 9.80665              # [m/s^2]
bodies:
  - name: spar
    position: [0, 0, 0]           # reference point: MWL on the hull axis [m]
    mass: "41772.7 t"             # table 4.1 (not used by coral-hydro)
    centre_of_gravity: [0, 0, -68.9]
    radii_of_gyration: [40.0, 40.0, 12.0]
    morison_members:
      - {name: hard_tank, end_a: [0, 0, 15.0], end_b: [0, 0, -68.9], diameter: 28.6, inner_diameter: 14.44,
         cd: 0.6, ca: 1.0, buoyancy: true, elements: 24}
      - {name: leg1, end_a: [10.1, 10.1, -68.9], end_b: [10.1, 10.1, -151.2], diameter: 3.0, cd: 1.0, ca: 1.0,
         buoyancy: true, elements: 12}
      - {name: leg2, end_a: [-10.1, 10.1, -68.9], end_b: [-10.1, 10.1, -151.2], diameter: 3.0, cd: 1.0, ca: 1.0,
         buoyancy: true, elements: 12}
      - {name: leg3, end_a: [-10.1, -10.1, -68.9], end_b: [-10.1, -10.1, -151.2], diameter: 3.0, cd: 1.0, ca: 1.0,
         buoyancy: true, elements: 12}
      - {name: leg4, end_a: [10.1, -10.1, -68.9], end_b: [10.1, -10.1, -151.2], diameter: 3.0, cd: 1.0, ca: 1.0,
         buoyancy: true, elements: 12}
      - {name: heave_plate1, end_a: [0, 0, -96.0], end_b: [0, 0, -96.3], diameter: 1.0, cd: 0.0, ca: 0.0,
         end_plate: {area: 654.2, ca: 2.5, cd: 4.0}, buoyancy: false, elements: 1}
      - {name: heave_plate2, end_a: [0, 0, -123.4], end_b: [0, 0, -123.7], diameter: 1.0, cd: 0.0, ca: 0.0,
         end_plate: {area: 654.2, ca: 2.5, cd: 4.0}, buoyancy: false, elements: 1}
      - {name: keel_tank, end_a: [0, 0, -151.2], end_b: [0, 0, -163.4], width: 28.6, height: 28.6, inner_diameter: 14.44,
         cd: 1.2, ca: 1.0, end_plate: {area: 654.2, ca: 2.5, cd: 2.0}, buoyancy: true, elements: 4}
analysis:
  frequency:
    omega: {min: 0.02, max: 2.0, n: 100}    # [rad/s]; coral-hydro extends the grid to --omega-top
    headings_deg: [0]
