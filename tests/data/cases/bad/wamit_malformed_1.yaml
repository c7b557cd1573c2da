# Malformed case for tests/cli/bad_inputs.sh (coral-rao must exit 1, write no result).
# what: WAMIT .1 file with a word in a number column (wamit/broken.1, line 7)
# expect: broken.1:7: Abar:
# expect: not a number
coral: 1
environment:
  water_depth: 100
  sea_states:
    - name: storm
      waves: {spectrum: jonswap, hs: 2.0, tp: 8.0}
bodies:
  - name: hemi
    mass: 261799
    centre_of_gravity: [0, 0, -2]
    radii_of_gyration: [3, 3, 3]
    hydrodynamics:
      wamit: {path: wamit/broken}
analysis:
  frequency:
    periods: {min: 4, max: 30, n: 20}
    headings_deg: [0]
