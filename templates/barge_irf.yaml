# CORAL template: the ITI barge (40 m x 40 m x 10 m, draft 4 m) from WAMIT data, for coral-irf
# (retardation functions, A(inf), state-space fits) and coral-rao.
# The WAMIT data come from NREL's FAST CertTest (see ../shared/data/SOURCES.md), water depth 150 m,
# ULEN = 1 m; the data live beside the checkout in ../shared/data/wamit/barge (a clone without
# shared/ cannot run this template).
#
# Water density and gravity: the WAMIT files are non-dimensional and do not record rho or g.
# This case uses rho = 1025 kg/m^3 and g = 9.80665 m/s^2 (the FAST/HydroDyn values of that
# CertTest). The state-space model barge.ss shipped with the data was fitted with rho = 1000 kg/m^3
# (found from the data, doc/irf-draft.md): to compare with it, run with
#   --set environment.water_density=1000
#
# Assumptions: the barge floats freely with its mass equal to the displaced mass
# 1025 * 40 * 40 * 4 = 6,560,000 kg, CoG 0.28 m below the waterline (ITI barge platform);
# radii of gyration 11.5 m (roll, pitch) and 16.3 m (yaw). The .hst is taken as not holding the
# weight term (the default); with no mooring, surge, sway and yaw have no natural period.
coral: 1
name: barge_irf
environment:
  water_depth: 150              # [m] as in the WAMIT run
  water_density: 1025           # [kg/m^3] see above
  gravity: 9.80665              # [m/s^2]
  sea_states:
    - name: operational
      waves: {spectrum: jonswap, hs: 2.0, tp: 8.0, gamma: 3.3, heading_deg: 0}
bodies:
  - name: barge
    mass: 6560000               # [kg]
    centre_of_gravity: [0, 0, -0.28]   # [m] body frame, origin on the waterline
    radii_of_gyration: [11.5, 11.5, 16.3]  # [m] about the CoG
    hydrodynamics:
      wamit:
        path: ../../shared/data/wamit/barge/barge
        ulen: 1.0               # [m]
        body_index: 1
analysis:
  frequency:
    periods: {min: 2.0, max: 30.0, n: 120}   # [s] (coral-rao only)
    headings_deg: [0]
