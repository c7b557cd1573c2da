# Malformed case for tests/cli/bad_inputs.sh (coral-rao must exit 1, write no result).
# what: centre_of_gravity with two values
# expect: vector_size.yaml:14: bodies[0].centre_of_gravity
# expect: expected 3 values (got 2)
coral: 1
environment:
  water_depth: 100
  sea_states:
    - name: storm
      waves: {spectrum: jonswap, hs: 2.0, tp: 8.0}
bodies:
  - name: buoy
    mass: 1.03e5
    centre_of_gravity: [0, -6]  # <- error
    radii_of_gyration: [4, 4, 2]
    morison_members:
      - {name: column, end_a: [0, 0, 2], end_b: [0, 0, -8], diameter: 4, cd: 0.6, ca: 1.0}
analysis:
  frequency:
    periods: {min: 4, max: 30, n: 20}
    headings_deg: [0]
