# Malformed case for tests/cli/bad_inputs.sh (coral-rao must exit 1, write no result).
# what: text where a number is expected
# expect: non_numeric.yaml:17: bodies[0].morison_members[0].cd
# expect: expected a number (got 'high')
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
      - {name: column, end_a: [0, 0, 2], end_b: [0, 0, -8], diameter: 4, cd: high, ca: 1.0}  # <- error
analysis:
  frequency:
    periods: {min: 4, max: 30, n: 20}
    headings_deg: [0]
