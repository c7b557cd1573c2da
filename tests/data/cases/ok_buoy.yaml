# A small valid Morison-only case (no WAMIT data): a ballasted column buoy with
# soft horizontal mooring. Positive control of tests/cli/bad_inputs.sh and the
# template the malformed cases in bad/ are derived from.
coral: 1
name: ok-buoy
environment:
  water_depth: 100
  sea_states:
    - name: storm
      waves: {spectrum: jonswap, hs: 2.0, tp: 8.0, heading_deg: 0}
bodies:
  - name: buoy
    mass: 1.03e5                         # = rho * pi/4 * 4^2 * 8 (displacement of the column)
    centre_of_gravity: [0, 0, -6]
    radii_of_gyration: [4, 4, 2]
    linear_stiffness: [[2e4, 0, 0, 0, 0, 0], [0, 2e4, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0],
                       [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 1e5]]
    morison_members:
      - {name: column, end_a: [0, 0, 2], end_b: [0, 0, -8], diameter: 4, cd: 0.6, ca: 1.0}
analysis:
  frequency:
    periods: {min: 4, max: 30, n: 20}
    headings_deg: [0]
outputs:
  points:
    - {name: top, body: buoy, point: [0, 0, 2]}
