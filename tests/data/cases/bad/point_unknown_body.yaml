# Malformed case for tests/cli/bad_inputs.sh (coral-rao must exit 1, write no result).
# what: output point on a body that does not exist
# expect: point_unknown_body.yaml:25: outputs.points[0].body
# expect: no body named 'bouy'
# expect: did you mean 'buoy'?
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
analysis:
  frequency:
    periods: {min: 4, max: 30, n: 20}
    headings_deg: [0]
outputs:
  points:
    - {name: top, body: bouy, point: [0, 0, 2]}  # <- error
