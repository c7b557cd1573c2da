# Malformed case for tests/cli/bad_inputs.sh (coral-rao must exit 1, write no result).
# what: WAMIT prefix in a folder that does not exist
# expect: wamit_missing_folder.yaml:17: bodies[0].hydrodynamics.wamit.path
# expect: does not exist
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
      wamit: {path: no_such_folder/sphere}  # <- error
analysis:
  frequency:
    periods: {min: 4, max: 30, n: 20}
    headings_deg: [0]
