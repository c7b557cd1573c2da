# tool: coral-hydro
# CORAL template (coral-hydro input): the dry-tree semisubmersible and the truss during truss mating,
# Yang (2009) chapter 7 (tables 7.1-7.2), as two bodies in one database (data/semi_truss/).
#   coral-hydro templates/hydro_semi_truss.yaml -o data/semi_truss --prefix semi_truss
# From sec. 7.3: semisubmersible at a constant 40.0 ft (12.19 m) draft with 2.0 ft (0.61 m) freeboard
# to the top of the pontoons (the columns stand clear of the water); truss legs of 7 ft (2.13 m)
# diameter; truss drafts 390.8 / 375.0 / 342.5 ft (this file: 390.8 ft = 119.1 m, the first condition).
# The dissertation gives no plan dimensions. Assumptions:
#   S1 ring pontoon 80 m x 80 m outside, 14 m wide, 12.80 m high (keel -12.19 m, top +0.61 m), modelled as
#      four vertical rectangular blocks (so that the pontoon waterplane carries the hydrostatics):
#      north/south blocks 80 m x 14 m, east/west blocks 14 m x 52 m between them;
#   S2 the columns are above the water at this draft and are left out;
#   S3 truss: four legs D 2.13 m at (+-10.1, +-10.1) m from +3.0 m to the soft tank, three heave plates
#      28.6 m x 28.6 m (654 m^2 net of a 12.8 m well; C_a,p 2.5 as the seed spar) at -50, -75 and -100 m,
#      soft tank 28.6 x 28.6 x 12.2 m at the bottom (keel -119.1 m) with its plate;
#   S4 the truss centre lies under the semi centre (0, 0); the two bodies do not interact in the database.
coral: 1
name: semi_truss
environment:
  water_depth: 914.4            # [m]
  water_density: 1025           # [kg/m^3]
  gravity: 9.80665              # [m/s^2]
bodies:
  - name: semi
    position: [0, 0, 0]
    mass: "14600 t"             # assumed (not used by coral-hydro)
    centre_of_gravity: [0, 0, 10.0]
    radii_of_gyration: [32.0, 32.0, 36.0]
    morison_members:
      - {name: pontoon_n, end_a: [0, 33.0, 0.61], end_b: [0, 33.0, -12.19], width: 80.0, height: 14.0}
      - {name: pontoon_s, end_a: [0, -33.0, 0.61], end_b: [0, -33.0, -12.19], width: 80.0, height: 14.0}
      - {name: pontoon_e, end_a: [33.0, 0, 0.61], end_b: [33.0, 0, -12.19], width: 14.0, height: 52.0}
      - {name: pontoon_w, end_a: [-33.0, 0, 0.61], end_b: [-33.0, 0, -12.19], width: 14.0, height: 52.0}
  - name: truss
    position: [0, 0, 0]
    mass: "11000 t"             # assumed (not used by coral-hydro)
    centre_of_gravity: [0, 0, -90.0]
    radii_of_gyration: [35.0, 35.0, 12.0]
    morison_members:
      - {name: leg1, end_a: [10.1, 10.1, 3.0], end_b: [10.1, 10.1, -106.9], diameter: 2.13}
      - {name: leg2, end_a: [-10.1, 10.1, 3.0], end_b: [-10.1, 10.1, -106.9], diameter: 2.13}
      - {name: leg3, end_a: [-10.1, -10.1, 3.0], end_b: [-10.1, -10.1, -106.9], diameter: 2.13}
      - {name: leg4, end_a: [10.1, -10.1, 3.0], end_b: [10.1, -10.1, -106.9], diameter: 2.13}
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
    headings_deg: [0]
