# tool: coral-hydro
# CORAL template (coral-hydro input): the extended TLP (ETLP) of Yang (2009), chapter 5, table 5.1,
# for the generated database in data/etlp/.
#   coral-hydro templates/hydro_etlp.yaml -o data/etlp --prefix etlp
# From table 5.1 / sec. 5.2-5.3: water depth 1,127.7 m, draft 32.6 m, displacement 90,017 st
# (81.66e6 kg, 79,670 m^3), four circular columns, ring pontoons with extensions outboard of the columns
# carrying three tendons per corner (figure 5.1). The dissertation gives no column or pontoon sizes.
# Assumptions (representative of ETLPs of this size; chosen to meet the displacement):
#   E1 columns D = 24.0 m at 61.0 m centre to centre (+-30.5 m), freeboard 20 m;
#   E2 ring pontoons 10.5 m wide x 9.0 m high between the column faces (37 m long), keel at -32.6 m;
#   E3 pontoon extensions 9.0 m x 9.0 m, 15 m long, outboard of each column along its diagonal;
#   E4 displaced volume 77,840 m^3 (2.3 % below the table); the centre of buoyancy is 19.2 m below MWL,
#      i.e. KB = 13.4 m, not the 18.2 m of table 5.1: constant-section columns standing on keel pontoons
#      cannot reach KB = 18.2 m with a 32.6 m draft (the columns alone have KB = 16.3 m).
coral: 1
name: etlp
environment:
  water_depth: 1127.7           # [m]
  water_density: 1025           # [kg/m^3]
  gravity: 9.80665              # [m/s^2]
bodies:
  - name: etlp
    position: [0, 0, 0]
    mass: "57750 t"             # table 5.1 total weight 63,659 st (not used by coral-hydro)
    centre_of_gravity: [0, 0, 15.5]   # KG 48.1 m above keel
    radii_of_gyration: [35.0, 35.0, 37.0]
    morison_members:
      - {name: column_ne, end_a: [30.5, 30.5, 20.0], end_b: [30.5, 30.5, -32.6], diameter: 24.0}
      - {name: column_nw, end_a: [-30.5, 30.5, 20.0], end_b: [-30.5, 30.5, -32.6], diameter: 24.0}
      - {name: column_sw, end_a: [-30.5, -30.5, 20.0], end_b: [-30.5, -30.5, -32.6], diameter: 24.0}
      - {name: column_se, end_a: [30.5, -30.5, 20.0], end_b: [30.5, -30.5, -32.6], diameter: 24.0}
      - {name: pontoon_n, end_a: [-18.5, 30.5, -28.1], end_b: [18.5, 30.5, -28.1], width: 10.5, height: 9.0}
      - {name: pontoon_s, end_a: [-18.5, -30.5, -28.1], end_b: [18.5, -30.5, -28.1], width: 10.5, height: 9.0}
      - {name: pontoon_e, end_a: [30.5, -18.5, -28.1], end_b: [30.5, 18.5, -28.1], width: 10.5, height: 9.0}
      - {name: pontoon_w, end_a: [-30.5, -18.5, -28.1], end_b: [-30.5, 18.5, -28.1], width: 10.5, height: 9.0}
      # extensions start on the column face (12 m from the axis along the diagonal) and run 15 m outboard
      - {name: extension_ne, end_a: [38.985, 38.985, -28.1], end_b: [49.592, 49.592, -28.1], width: 9.0, height: 9.0}
      - {name: extension_nw, end_a: [-38.985, 38.985, -28.1], end_b: [-49.592, 49.592, -28.1], width: 9.0, height: 9.0}
      - {name: extension_sw, end_a: [-38.985, -38.985, -28.1], end_b: [-49.592, -49.592, -28.1], width: 9.0, height: 9.0}
      - {name: extension_se, end_a: [38.985, -38.985, -28.1], end_b: [49.592, -49.592, -28.1], width: 9.0, height: 9.0}
analysis:
  frequency:
    omega: {min: 0.02, max: 2.0, n: 100}    # [rad/s]
    headings_deg: [0]
