# Malformed case for tests/cli/bad_inputs.sh (coral-rao must exit 1, write no result).
# what: WAMIT prefix whose folder holds no WAMIT file
# expect: wamit_missing_files.yaml:17: bodies[0].hydrodynamics.wamit.path
# expect: no WAMIT file found for prefix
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
      wamit: {path: wamit/empty/nothing}  # <- error
analysis:
  frequency:
    periods: {min: 4, max: 30, n: 20}
    headings_deg: [0]
