# CORAL template: a freely floating hemisphere (R = 5 m) from WAMIT data, for coral-rao.
# The WAMIT run (WEC-Sim BEMIO example, see ../shared/data/SOURCES.md) used water depth 50 m,
# rho = 1000 kg/m^3, g = 9.81 m/s^2 and ULEN = 1 m; the data live beside the checkout in
# ../shared/data/wamit/hemisphere (a clone without shared/ cannot run this template).
#
# Assumptions: the body floats freely with its mass equal to the displaced mass
# rho * 2/3 pi R^3 = 261,799 kg; CoG 2 m below the waterline (the WAMIT run put it on the
# waterline, which its .hst already includes: hst_includes_weight gives the mass/CoG it used,
# so CORAL removes that weight term and adds this body's); radii of gyration 3 m.
coral: 1
name: hemisphere
environment:
  water_depth: 50               # [m]
  water_density: 1000           # [kg/m^3] as in the WAMIT run
  gravity: 9.81                 # [m/s^2] as in the WAMIT run
  sea_states:
    - name: moderate
      waves: {spectrum: jonswap, hs: 2.0, tp: 8.0, gamma: 3.3, heading_deg: 0}
bodies:
  - name: hemisphere
    mass: 261799                # [kg]
    centre_of_gravity: [0, 0, -2.0]
    radii_of_gyration: [3.0, 3.0, 3.0]
    quadratic_damping:          # viscous roll/pitch damping [N m s^2/rad^2]
      - [0, 0, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0]
      - [0, 0, 0, 2.0e6, 0, 0]
      - [0, 0, 0, 0, 2.0e6, 0]
      - [0, 0, 0, 0, 0, 0]
    hydrodynamics:
      wamit:
        path: ../../shared/data/wamit/hemisphere/sphere
        ulen: 1.0
        body_index: 1
        hst_includes_weight: {mass: 261799, cog: [0, 0, 0]}
analysis:
  frequency:
    periods: {min: 2.0, max: 30.0, n: 120}   # [s]
    headings_deg: [0]           # the database holds heading 0 only
    drag_linearisation: {tolerance: 1.0e-4, max_iterations: 50}
outputs:
  points:
    - {name: rim, body: hemisphere, point: [5.0, 0, 0]}
