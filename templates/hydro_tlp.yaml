# tool: coral-hydro
# CORAL template (coral-hydro input): the four-column TLP of Yang (2009), chapter 6, table 6.1
# (Kim et al. 2001), for the generated database in data/tlp/.
#   coral-hydro templates/hydro_tlp.yaml -o data/tlp --prefix tlp
# From table 6.1 / sec. 6.2: water depth 914.36 m; four circular columns D = 16.46 m, centre to centre
# 60.96 m, freeboard 20.42 m; in-place draft 24.38 m; rectangular pontoons 8.23 m wide x 7.31 m high at
# the keel connecting the columns. Check: displaced volume 31,457 m^3 (32,243 t; weight + tendon + riser
# pretension of sec. 6.2 = 32,776 t) and centre of buoyancy 15.10 m below MWL (15.18 m in the text).
# Assumptions: T1 the pontoons run between the column faces (44.5 m long) with their bottom at the keel;
# T2 sharp-cornered pontoons and no column corner radii; T3 deck, porches and appurtenances left out.
coral: 1
name: tlp
environment:
  water_depth: 914.36           # [m]
  water_density: 1025           # [kg/m^3]
  gravity: 9.80665              # [m/s^2]
bodies:
  - name: tlp
    position: [0, 0, 0]         # MWL at the hull centre
    mass: "24157 t"             # table 6.2 (not used by coral-hydro)
    centre_of_gravity: [0, 0, 8.56]
    radii_of_gyration: [33.19, 33.19, 32.40]
    morison_members:
      - {name: column_ne, end_a: [30.48, 30.48, 20.42], end_b: [30.48, 30.48, -24.38], diameter: 16.46}
      - {name: column_nw, end_a: [-30.48, 30.48, 20.42], end_b: [-30.48, 30.48, -24.38], diameter: 16.46}
      - {name: column_sw, end_a: [-30.48, -30.48, 20.42], end_b: [-30.48, -30.48, -24.38], diameter: 16.46}
      - {name: column_se, end_a: [30.48, -30.48, 20.42], end_b: [30.48, -30.48, -24.38], diameter: 16.46}
      # pontoons: axis at the pontoon centre height (keel + 3.655 m); width horizontal, height vertical
      - {name: pontoon_n, end_a: [-22.25, 30.48, -20.725], end_b: [22.25, 30.48, -20.725], width: 8.23, height: 7.31}
      - {name: pontoon_s, end_a: [-22.25, -30.48, -20.725], end_b: [22.25, -30.48, -20.725], width: 8.23, height: 7.31}
      - {name: pontoon_e, end_a: [30.48, -22.25, -20.725], end_b: [30.48, 22.25, -20.725], width: 8.23, height: 7.31}
      - {name: pontoon_w, end_a: [-30.48, -22.25, -20.725], end_b: [-30.48, 22.25, -20.725], width: 8.23, height: 7.31}
analysis:
  frequency:
    omega: {min: 0.02, max: 2.0, n: 100}    # [rad/s]
    headings_deg: [0]
