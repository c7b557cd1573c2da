# Malformed case for tests/cli/bad_inputs.sh (coral-rao must exit 1, write no result).
# what: linear_stiffness with a row of 5 values
# expect: stiffness_size.yaml:21: bodies[0].linear_stiffness[2]
# expect: expected a row of 6 values
coral: 1
environment:
  water_depth: 100
  sea_states:
    - name: storm
      waves: {spectrum: jonswap, hs: 2.0, tp: 8.0}
bodies:
  - name: buoy
    mass: 1.03e5
    centre_of_gravity: [0, 0, -6]
    radii_of_gyration: [4, 4, 2]
    morison_members:
      - {name: column, end_a: [0, 0, 2], end_b: [0, 0, -8], diameter: 4, cd: 0.6, ca: 1.0}
    linear_stiffness:
      - [2e4, 0, 0, 0, 0, 0]
      - [0, 2e4, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0]  # <- error
      - [0, 0, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0]
analysis:
  frequency:
    periods: {min: 4, max: 30, n: 20}
    headings_deg: [0]
