# CORAL template: wave and wind realisations for the 100-year hurricane of the seed truss spar
# (Yang 2009, table 4.5), for coral-env (and the time-domain tools that share analysis.time).
# The duration is cut to 30 minutes so that the CLI test runs in seconds; production runs use
# 10800 s (3 hours) at dt 0.05 s. The body is the seed spar of templates/seed_spar.yaml (its
# assumptions A1-A9 are listed there), so coral-rao also runs this case.
#
#   coral-env templates/env_storm.yaml -o out/env_storm
#
# writes waves.csv, wind.csv, wave_spectra.csv, wind_spectra.csv, summary.json and plots.
# Units: plain numbers are SI; angles in *_deg keys are degrees.
coral: 1
name: env-storm
environment:
  water_depth: 914.4            # [m] 3,000 ft
  water_density: 1025           # [kg/m^3]
  gravity: 9.80665              # [m/s^2]
  air_density: 1.225            # [kg/m^3]
  sea_states:
    - name: 100yr               # table 4.5: Hs 12.19 m, Tp 14 s, gamma 2.4, 1-hour wind 41.82 m/s at 10 m
      waves:
        spectrum: jonswap       # jonswap | pierson-moskowitz | table | regular | none
        hs: 12.19               # [m] significant wave height
        tp: 14.0                # [s] peak period
        gamma: 2.4              # [-] peak enhancement
        heading_deg: 0          # direction of propagation, counter-clockwise from +x
        spreading: {type: cos2s, s: 10}   # single-summation directions drawn from cos^2s((theta - 0)/2)
      wind:
        spectrum: api           # API RP 2A spectrum; api | npd | constant | none
        speed: 41.82            # [m/s] 1-hour mean at reference_height
        reference_height: 10    # [m] above MWL (coral-env writes the record at this height unless --wind-height)
        heading_deg: 0
        turbulence_intensity: null        # [-] sigma_u / V(z); null: API RP 2A I(z) (0.164 at 10 m)
        api_peak_coefficient: 0.025       # [-] f_p = c V(z) / z
        discretisation: equal-area        # equal-area (Yang 2009 eq. 3.17-3.23) | uniform-period
      current:
        heading_deg: 0
        profile: [[0.0, 1.50], [29.99, 1.15], [60.01, 0.56], [90.0, 0.10], [914.36, 0.10]]
    - name: 100yr_npd           # the same storm with the NPD (ISO 19901-1) wind spectrum and profile
      waves: {spectrum: jonswap, hs: 12.19, tp: 14.0, gamma: 2.4, heading_deg: 0}
      wind: {spectrum: npd, speed: 41.82, reference_height: 10, heading_deg: 0, discretisation: equal-area}
bodies:
  - name: spar
    position: [0, 0, 0]           # reference point: MWL on the hull axis [m]
    orientation_deg: [0, 0, 0]
    mass: "41772.7 t"             # total weight, table 4.1
    centre_of_gravity: [0, 0, -68.9]   # [m] body frame
    radii_of_gyration: [40.0, 40.0, 12.0]   # [m] about the CoG (A6)
    linear_stiffness:             # equivalent mooring + TTRs (A8) [N/m, N, N m]
      - [6.591e4, 0, 0, 0, -9.736e6, 0]
      - [0, 6.591e4, 0, 9.736e6, 0, 0]
      - [0, 0, 6.062e6, 0, 0, 0]
      - [0, 9.736e6, 0, 1.691e9, 0, 0]
      - [-9.736e6, 0, 0, 0, 1.691e9, 0]
      - [0, 0, 0, 0, 0, 1.28e7]
    morison_members:
      - {name: hard_tank, end_a: [0, 0, 15.0], end_b: [0, 0, -68.9], diameter: 28.6, inner_diameter: 14.44,
         cd: 0.6, ca: 1.0, buoyancy: true, elements: 24}
      - {name: leg1, end_a: [10.1, 10.1, -68.9], end_b: [10.1, 10.1, -151.2], diameter: 3.0, cd: 1.0, ca: 1.0,
         buoyancy: true, elements: 12}
      - {name: leg2, end_a: [-10.1, 10.1, -68.9], end_b: [-10.1, 10.1, -151.2], diameter: 3.0, cd: 1.0, ca: 1.0,
         buoyancy: true, elements: 12}
      - {name: leg3, end_a: [-10.1, -10.1, -68.9], end_b: [-10.1, -10.1, -151.2], diameter: 3.0, cd: 1.0, ca: 1.0,
         buoyancy: true, elements: 12}
      - {name: leg4, end_a: [10.1, -10.1, -68.9], end_b: [10.1, -10.1, -151.2], diameter: 3.0, cd: 1.0, ca: 1.0,
         buoyancy: true, elements: 12}
      - {name: heave_plate1, end_a: [0, 0, -96.0], end_b: [0, 0, -96.3], diameter: 1.0, cd: 0.0, ca: 0.0,
         end_plate: {area: 654.2, ca: 2.5, cd: 4.0}, buoyancy: false, elements: 1}
      - {name: heave_plate2, end_a: [0, 0, -123.4], end_b: [0, 0, -123.7], diameter: 1.0, cd: 0.0, ca: 0.0,
         end_plate: {area: 654.2, ca: 2.5, cd: 4.0}, buoyancy: false, elements: 1}
      - {name: keel_tank, end_a: [0, 0, -151.2], end_b: [0, 0, -163.4], width: 28.6, height: 28.6, inner_diameter: 14.44,
         cd: 1.2, ca: 1.0, end_plate: {area: 654.2, ca: 2.5, cd: 2.0}, buoyancy: true, elements: 4}
    wind_areas:
      - {area: 2921, centre: [0, 0, 36.5], cs: 1.0, ch: 1.0}    # topsides, table 4.1 (used by coral-sim)
analysis:
  frequency:
    omega: {min: 0.01, max: 2.0, n: 200}    # [rad/s] (coral-rao screening of the same case)
    headings_deg: [0]
  time:
    sea_state: 100yr            # the sea state that drives coral-sim (coral-env realises all of them)
    duration: 1800              # [s] record length T; d omega = 2 pi / T = 3.49e-3 rad/s
    dt: 0.25                    # [s] time step; must divide duration (Nyquist pi/dt = 12.6 rad/s)
    ramp: 100                   # [s] start-up ramp of coral-sim (coral-env writes unramped records)
    seed: 1                     # random phases, amplitudes and directions; the wind uses seed + a fixed offset
    wave_grid:
      omega_min: 0.2            # [rad/s] lowest wave component
      omega_max: 2.5            # [rad/s] highest wave component
      method: record-length     # record-length (omega_n = n 2 pi / T) | equal-energy | jittered (these take n)
      amplitudes: deterministic # deterministic a = sqrt(2 S d omega) | rayleigh
