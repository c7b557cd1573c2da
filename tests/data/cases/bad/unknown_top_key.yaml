# Malformed case for tests/cli/bad_inputs.sh (coral-rao must exit 1, write no result).
# what: unknown top-level key (typo of analysis)
# expect: unknown_top_key.yaml:18: analyses
# expect: did you mean 'analysis'?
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
analyses:  # <- error
  frequency: {periods: [10], headings_deg: [0]}
