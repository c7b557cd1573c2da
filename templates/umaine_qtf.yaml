# tool: coral-qtf   (this template has second-order WAMIT files only: coral-rao cannot run it)
# CORAL template: second-order wave forces on the IEA 15 MW VolturnUS-S semisubmersible (UMaine) with
# coral-qtf. The WAMIT data (IEA-15-240-RWT @ 6b3fd8a, see ../shared/data/SOURCES.md) are the full
# difference- and sum-frequency QTFs only (.12d/.12s, heading 0 deg, 0.25-2.5 rad/s, ULEN = 1 m):
# coral-qtf needs no other WAMIT file. They live beside the checkout in ../shared/data.
#
# The time record is short (duration 1200 s at dt 0.5 s) so that the CLI test runs in a second; a
# design run uses duration: 10800 and dt: 0.1 (about 4,000 components on the record-length grid).
# For the Newman path on the hemisphere mean-drift files (.7/.8/.9) run e.g.
#   coral-qtf templates/umaine_qtf.yaml --set bodies[0].hydrodynamics.wamit.path=../../shared/data/wamit/hemisphere_drift/sphere
# (see doc/qtf-draft.md); --source newman uses the Newman approximation on the diagonal of the .12d.
coral: 1
name: umaine_semi_qtf
environment:
  water_depth: 200              # [m] as in the WAMIT run
  water_density: 1025           # [kg/m^3]
  gravity: 9.80665              # [m/s^2]
  sea_states:
    - name: operational
      waves: {spectrum: jonswap, hs: 6.0, tp: 10.0, gamma: 2.0, heading_deg: 0}   # [m], [s], [-], [deg]
    - name: extreme
      waves: {spectrum: jonswap, hs: 10.0, tp: 13.0, gamma: 2.2, heading_deg: 0}
bodies:
  - name: semi
    mass: 1.7838e7              # [kg] hull + ballast + tower + RNA (IEA-15-240-RWT report, approximate)
    centre_of_gravity: [0, 0, -14.94]   # [m]
    radii_of_gyration: [31.6, 31.6, 36.6]  # [m]
    hydrodynamics:
      wamit:
        path: ../../shared/data/wamit/umaine_semi_qtf/IEA-15-240-RWT-UMaineSemi   # prefix (.12d, .12s)
        ulen: 1.0               # [m] WAMIT length scale
        body_index: 1
analysis:
  time:
    sea_state: operational      # sea state of the force record
    duration: 1200              # [s] record length (sets d omega = 2 pi / duration)
    dt: 0.5                     # [s] must divide the duration (record-length grid)
    seed: 1                     # random phases (same realisation as coral-env / coral-sim)
    wave_grid: {omega_min: 0.2, omega_max: 2.5, method: record-length}   # [rad/s]
