# Malformed case for tests/cli/bad_inputs.sh (coral-rao must exit 1, write no result).
# what: an empty bodies list
# expect: no_bodies.yaml:11: bodies
# expect: at least one body
coral: 1
environment:
  water_depth: 100
  sea_states:
    - name: storm
      waves: {spectrum: jonswap, hs: 2.0, tp: 8.0}
bodies: []  # <- error
analysis:
  frequency:
    periods: {min: 4, max: 30, n: 20}
    headings_deg: [0]
