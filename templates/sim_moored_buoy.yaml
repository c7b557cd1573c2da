# tool: coral-sim
# CORAL template: coupled time-domain simulation (coral-sim) of a spar buoy on three chains in
# 50 m of water, in an irregular sea. The run is kept SHORT (60 s simulated, dt 0.1 s) so that the
# template test stays fast; a design run uses duration: 10800 (3 h) and checks dt convergence.
#
#   coral-sim templates/sim_moored_buoy.yaml -o out/buoy --progress
#
# Outputs: timeseries.csv, statistics.csv, summary.json, motions_buoy.png, tensions.png,
# environment.png, checkpoint.bin (see doc/drafts/coral-sim.md §Tool).
# Units: plain numbers are SI; strings may carry units ("12.5 ft").
coral: 1
name: sim-moored-buoy
environment:
  water_depth: 50                 # [m] flat seabed at z = -50 m
  water_density: 1025             # [kg/m^3]
  gravity: 9.80665                # [m/s^2]
  sea_states:
    - name: operating
      waves: {spectrum: jonswap, hs: 2.0, tp: 8.0, gamma: 3.3, heading_deg: 0}   # [m], [s]
bodies:
  - name: buoy
    position: [0, 0, 0]           # [m] reference point: on the axis at the still-water line
    mass: 2.7e5                   # [kg]; buoyancy at rest 2.84 MN, weight 2.65 MN: the chains take the rest
    centre_of_gravity: [0, 0, -6] # [m] body frame (centre of buoyancy at -5 m)
    radii_of_gyration: [4, 4, 3]  # [m] about the CoG
    linear_damping:               # [N s/m, N m s/rad] extra linear damping (radiation of a Morison hull)
      - [2.0e4, 0, 0, 0, 0, 0]
      - [0, 2.0e4, 0, 0, 0, 0]
      - [0, 0, 5.0e4, 0, 0, 0]
      - [0, 0, 0, 1.0e6, 0, 0]
      - [0, 0, 0, 0, 1.0e6, 0]
      - [0, 0, 0, 0, 0, 1.0e5]
    morison_members:
      - {name: hull, end_a: [0, 0, 3], end_b: [0, 0, -10], diameter: 6.0, cd: 0.8, ca: 1.0, buoyancy: true,
         elements: 13}
line_types:
  - name: chain
    diameter: 0.1                 # [m] hydrodynamic diameter
    mass_per_length: 60           # [kg/m] in air
    ea: 5.0e8                     # [N]
    ei: 0                         # [N m^2]
    mbl: 3.0e6                    # [N] minimum breaking load
    cd: 1.2                       # normal drag coefficient
    ca: 1.0                       # normal added-mass coefficient
lines:
  - name: chain1
    segments: [{type: chain, length: 170, elements: 17}]
    end_a: {anchor: [150, 0, -50]}               # [m] inertial
    end_b: {body: buoy, point: [3, 0, -8]}       # [m] body frame (fairlead)
    seabed: {stiffness: 2.0e4}                   # [N/m^2]
    outputs: {tension_at: [0.5]}                 # fraction of the length: channel chain1.tension_at_0.5
  - name: chain2
    segments: [{type: chain, length: 170, elements: 17}]
    end_a: {anchor: [-75, 129.904, -50]}
    end_b: {body: buoy, point: [-1.5, 2.598, -8]}
    seabed: {stiffness: 2.0e4}
  - name: chain3
    segments: [{type: chain, length: 170, elements: 17}]
    end_a: {anchor: [-75, -129.904, -50]}
    end_b: {body: buoy, point: [-1.5, -2.598, -8]}
    seabed: {stiffness: 2.0e4}
analysis:
  time:
    sea_state: operating          # the sea state that drives the run
    duration: 60                  # [s] SHORT for the template test (design: 10800)
    dt: 0.1                       # [s] time step of bodies and lines
    ramp: 20                      # [s] half-cosine ramp of the environmental loads
    seed: 1                       # random phases (same realisation as coral-env)
    wave_grid: {omega_min: 0.3, omega_max: 2.5, method: equal-energy, n: 60}   # [rad/s]
  simulation:
    initial: static               # start from the static equilibrium (body + lines)
    output_interval: 0.2          # [s] rows of timeseries.csv (a whole multiple of dt)
    checkpoint_interval: 30       # [s] checkpoint.bin every 30 s of simulated time
    wave_point: [0, 0]            # [m] x, y of wave.elevation
outputs:
  points:
    - {name: fairlead1, body: buoy, point: [3, 0, -8]}
