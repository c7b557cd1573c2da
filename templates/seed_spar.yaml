# CORAL template: the seed truss spar of Yang (2009), chapter 4 (tables 4.1-4.3, 4.5),
# modelled from Morison members for linear frequency-domain screening (coral-rao).
# This is the embedded default case of `make demo`.
#
# Data taken from the dissertation:
#   draft 163.4 m, hard tank diameter 28.6 m and length 68.9 m, centre well 12.8 m x 12.8 m,
#   keel (soft) tank side 28.6 m and height 12.2 m with a 12.8 m x 12.8 m well,
#   total mass 41,772.7 t with its centre of gravity 68.9 m below MWL, topsides CP 36.5 m
#   above MWL with 2,921 m^2 wind area, water depth 914.4 m (3,000 ft), the three hurricane
#   sea states of table 4.5 (Hs, Tp, gamma, wind speed, current profiles), 8 TTRs with
#   5,248.9 kN top tension on tensioners of linear stiffness n T0 / z0 = 757.75 kN/m.
#
# Assumptions (the dissertation does not give these; each is a representative value):
#   A1 the hard tank spans MWL to 68.9 m below it, with a 15 m freeboard above MWL;
#   A2 the square centre wells are replaced by circular wells of equal area (D = 14.44 m);
#   A3 the truss is four vertical legs of 3.0 m diameter at (+-10.1 m, +-10.1 m), sealed
#      (buoyant); braces are left out;
#   A4 two heave plates of 28.6 m x 28.6 m (654 m^2 net of the well) at 96.3 m and 123.7 m
#      below MWL (truss in thirds), axial drag coefficient 4.0 (added mass: A9);
#   A5 the keel tank is buoyant and its bottom acts as a plate (added mass A9, cd 2.0);
#   A6 radii of gyration about the CoG 40 m (roll, pitch) and 12 m (yaw);
#   A7 drag coefficients: hard tank 0.6, keel tank 1.2, truss legs 1.0; added mass 1.0;
#   A8 the mooring and the 8 TTRs enter as an equivalent linear stiffness about the reference
#      point (MWL, hull axis) until coral-static computes it from the lines. Horizontal springs
#      at a point of depth z add K11 = k, K15 = k z, K55 = k z^2 (and the sway/roll mirror):
#        mooring 10 kN/m at the fairleads (z = -60 m);
#        the 8 risers as taut strings below the keel guide: T/L = 8 x 5248.9 kN / 751 m
#        = 55.9 kN/m at the keel (z = -163.4 m);
#        heave: 8 tensioners x 757.75 kN/m = 6.062e6 N/m (riser stretch neglected);
#        roll/pitch: 4.2e7 N of riser tension pulling down at the deck (+20 m) and 1.67e7 N of
#        mooring vertical force at the fairleads (-60 m): K44 = K55 += -sum F_v z = 1.62e8 N m;
#        yaw: 1.28e7 N m/rad (mooring, tuned to the 136 s yaw period of table 4.4).
#   A9 heave-plate added-mass coefficient 2.5 on the equivalent sphere volume (3x the isolated
#      square plate, for the water trapped between plates and keel tank), chosen so that the
#      heave period is near the 22.4 s of table 4.4 (linear tensioner).
# Units: plain numbers are SI; strings may carry units ("12.5 ft").
coral: 1
name: seed-spar
environment:
  water_depth: 914.4            # [m] 3,000 ft
  water_density: 1025           # [kg/m^3]
  gravity: 9.80665              # [m/s^2]
  air_density: 1.225            # [kg/m^3]
  sea_states:                   # table 4.5, waves and current collinear at 0 deg
    - name: 10yr
      waves: {spectrum: jonswap, hs: 7.59, tp: 11.9, gamma: 2.4, heading_deg: 0}
      wind: {spectrum: api, speed: 26.18, reference_height: 10, heading_deg: 0}
      current:
        heading_deg: 0
        profile: [[0.0, 0.79], [29.99, 0.60], [60.01, 0.29], [90.0, 0.10], [914.36, 0.10]]
    - name: 100yr
      waves: {spectrum: jonswap, hs: 12.19, tp: 14.0, gamma: 2.4, heading_deg: 0}
      wind: {spectrum: api, speed: 41.82, reference_height: 10, heading_deg: 0}
      current:
        heading_deg: 0
        profile: [[0.0, 1.50], [29.99, 1.15], [60.01, 0.56], [90.0, 0.10], [914.36, 0.10]]
    - name: 1000yr
      waves: {spectrum: jonswap, hs: 15.57, tp: 15.6, gamma: 3.0, heading_deg: 0}
      wind: {spectrum: api, speed: 45.22, reference_height: 10, heading_deg: 0}
      current:
        heading_deg: 0
        profile: [[0.0, 2.50], [5.0, 2.50], [24.99, 1.19], [50.02, 1.12], [80.49, 0.74], [100.0, 0.31],
                  [150.02, 0.29], [300.0, 0.27], [914.36, 0.0]]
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
  frequency:
    omega: {min: 0.01, max: 2.0, n: 400}    # [rad/s]
    headings_deg: [0, 45, 90]
    drag_linearisation: {tolerance: 1.0e-3, max_iterations: 50}
outputs:
  points:
    - {name: topsides_cog, body: spar, point: [0, 0, 35.9]}   # table 4.1 topsides VCG
    - {name: fairlead, body: spar, point: [14.3, 0, -60.0]}
    - {name: keel, body: spar, point: [0, 0, -163.4]}
