# Malformed case for tests/cli/bad_inputs.sh (coral-rao must exit 1, write no result).
# what: the same key twice in one map (YAML keeps the first silently)
# expect: duplicate_key.yaml:16: bodies[0].mass
# expect: duplicate key 'mass' (first given at line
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
    mass: 2.0e5  # <- error
    morison_members:
      - {name: column, end_a: [0, 0, 2], end_b: [0, 0, -8], diameter: 4, cd: 0.6, ca: 1.0}
analysis:
  frequency:
    periods: {min: 4, max: 30, n: 20}
    headings_deg: [0]
