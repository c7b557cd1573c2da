# Malformed case for tests/cli/bad_inputs.sh (coral-rao must exit 1, write no result).
# what: both mass_matrix and mass given
# expect: mass_and_matrix.yaml:13: bodies[0].mass
# expect: either mass_matrix or mass
coral: 1
environment:
  water_depth: 100
  sea_states:
    - name: storm
      waves: {spectrum: jonswap, hs: 2.0, tp: 8.0}
bodies:
  - name: buoy
    mass: 1.03e5  # <- error
    mass_matrix: [[1.03e5, 0, 0, 0, 0, 0], [0, 1.03e5, 0, 0, 0, 0], [0, 0, 1.03e5, 0, 0, 0],
                  [0, 0, 0, 1.6e6, 0, 0], [0, 0, 0, 0, 1.6e6, 0], [0, 0, 0, 0, 0, 4e5]]
    morison_members:
      - {name: column, end_a: [0, 0, 2], end_b: [0, 0, -8], diameter: 4, cd: 0.6, ca: 1.0}
analysis:
  frequency:
    periods: {min: 4, max: 30, n: 20}
    headings_deg: [0]
