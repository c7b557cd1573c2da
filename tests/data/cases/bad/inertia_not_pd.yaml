# Malformed case for tests/cli/bad_inputs.sh (coral-rao must exit 1, write no result).
# what: inertia tensor that is not positive definite
# expect: inertia_not_pd.yaml:15: bodies[0].inertia
# expect: not positive definite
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
    inertia: {ixx: 1.6e6, iyy: 1.6e6, izz: 4e5, ixy: 2e6}  # <- error
    morison_members:
      - {name: column, end_a: [0, 0, 2], end_b: [0, 0, -8], diameter: 4, cd: 0.6, ca: 1.0}
analysis:
  frequency:
    periods: {min: 4, max: 30, n: 20}
    headings_deg: [0]
