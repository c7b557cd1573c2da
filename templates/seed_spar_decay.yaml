# tool: coral-decay
# CORAL template: free-decay tests of the seed truss spar (Yang 2009, chapter 4), the model of
# templates/seed_spar.yaml (see the assumptions A1-A9 there) in calm water. coral-decay releases
# the spar from an offset along each DOF, measures the period and the log-decrement damping per
# cycle and compares the periods with coral-rao's undamped natural periods (natural_periods.csv),
# as the dissertation's table 4.4 does.
#
# Damping: the hull has Morison members only (no radiation damping), so all damping here is the
# quadratic drag of the members on the relative velocity; the damping ratio grows with the
# amplitude (fit zeta1 + zeta2 A in natural_periods.csv). Run time: about a minute on one core.
coral: 1
name: seed-spar-decay
environment:
  water_depth: 914.4            # [m] 3,000 ft
  water_density: 1025           # [kg/m^3]
  gravity: 9.80665              # [m/s^2]
  air_density: 1.225            # [kg/m^3]
bodies:
  - name: spar
    position: [0, 0, 0]           # reference point: MWL on the hull axis [m]
    orientation_deg: [0, 0, 0]
    mass: "41772.7 t"             # total weight, table 4.1
    centre_of_gravity: [0, 0, -68.9]   # [m] body frame
    radii_of_gyration: [40.0, 40.0, 12.0]   # [m] about the CoG (A6)
    linear_stiffness:             # equivalent mooring + TTRs (A8) [N/m, N, N m]
      - [6.591e4, 0, 0, 0, -9.736e6, 0]
      - [0, 6.591e4, 0, 9.736e6, 0, 0]
      - [0, 0, 6.062e6, 0, 0, 0]
      - [0, 9.736e6, 0, 1.691e9, 0, 0]
      - [-9.736e6, 0, 0, 0, 1.691e9, 0]
      - [0, 0, 0, 0, 0, 1.28e7]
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
    wind_areas:
      - {area: 2921, centre: [0, 0, 36.5], cs: 1.0, ch: 1.0}    # topsides, table 4.1 (used by coral-sim)
analysis:
  decay:
    static_equilibrium: true      # start from the static equilibrium of the model
    radiation: none               # no WAMIT data: nothing to convolve
    drag: true                    # Morison drag of the members (the only damping of this model)
    skip_cycles: 0
    min_amplitude_ratio: 0.01     # the analysis stops below 1 % of the largest amplitude
    drift_correction: true        # surge and pitch are coupled: remove the other mode's slow drift
    tests:                        # durations of about 5-10 periods keep the template quick
      - {body: spar, dof: surge, displacement: 5.0, duration: 1500, dt: 0.5}        # [m], [s]
      - {body: spar, dof: sway, displacement: 5.0, duration: 1500, dt: 0.5}
      - {body: spar, dof: heave, displacement: 2.0, duration: 300, dt: 0.2}
      - {body: spar, dof: roll, displacement_deg: 2.0, duration: 500, dt: 0.25}    # [deg]
      - {body: spar, dof: pitch, displacement_deg: 2.0, duration: 500, dt: 0.25}
      - {body: spar, dof: yaw, displacement_deg: 2.0, duration: 1000, dt: 0.5}
  frequency:
    omega: {min: 0.01, max: 2.0, n: 400}    # [rad/s]
    headings_deg: [0, 45, 90]
    drag_linearisation: {tolerance: 1.0e-3, max_iterations: 50}
outputs:
  points:
    - {name: topsides_cog, body: spar, point: [0, 0, 35.9]}   # table 4.1 topsides VCG
    - {name: fairlead, body: spar, point: [14.3, 0, -60.0]}
    - {name: keel, body: spar, point: [0, 0, -163.4]}
