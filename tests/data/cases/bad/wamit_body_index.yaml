# Malformed case for tests/cli/bad_inputs.sh (coral-rao must exit 1, write no result).
# what: body_index 2 of a one-body WAMIT run (shared hemisphere data)
# needs: shared
# expect: wamit_body_index.yaml:19: bodies[0].hydrodynamics.wamit
# expect: body_index 2
# expect: holds 1 bodies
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
      wamit: {path: ../../../../../shared/data/wamit/hemisphere/sphere, body_index: 2}  # <- error
analysis:
  frequency:
    periods: {min: 4, max: 30, n: 20}
    headings_deg: [0]
