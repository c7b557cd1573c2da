# The moored buoy of moored_buoy.yaml with a frequency-domain analysis whose mooring stiffness comes
# from its three FE chains (analysis.frequency.mooring: lines), a wind area and a sea state with
# steady wind and current for moored statics with environmental loads:
#   coral-rao templates/moored_buoy_rao.yaml -o out/buoy_rao                      # lines linearised in calm water
#   coral-rao templates/moored_buoy_rao.yaml --mooring-sea-state storm -o out/r    # ... at the storm's mean offset
#   coral-static templates/moored_buoy_rao.yaml --moored --sea-state storm -o out/s  # wind + current offset
coral: 1
name: moored-buoy-rao
environment:
  water_depth: 50                 # [m] flat seabed at z = -50 m
  water_density: 1025             # [kg/m^3]
  gravity: 9.80665                # [m/s^2]
  air_density: 1.225              # [kg/m^3]
  sea_states:
    - name: storm
      waves: {spectrum: jonswap, hs: 2.0, tp: 7.0, gamma: 2.0, heading_deg: 0}   # [m], [s]
      wind: {spectrum: constant, speed: 20.0, reference_height: 10, heading_deg: 0}  # 1-hour mean [m/s]
      current:
        heading_deg: 0            # direction the current flows towards
        profile:                  # [depth below MWL (m), speed (m/s)]
          - [0.0, 0.5]
          - [50.0, 0.2]
bodies:
  - name: buoy
    position: [0, 0, 0]           # [m] reference point: on the axis at the still-water line
    mass: 2.7e5                   # [kg]; buoyancy at rest 2.84 MN, weight 2.65 MN: the chains take the rest
    centre_of_gravity: [0, 0, -6] # [m] body frame (centre of buoyancy at -5 m)
    radii_of_gyration: [4, 4, 3]  # [m] about the CoG
    morison_members:
      - {name: hull, end_a: [0, 0, 3], end_b: [0, 0, -10], diameter: 6.0, cd: 0.8, ca: 1.0, buoyancy: true,
         elements: 13}
    wind_areas:                   # 3 m freeboard x 6 m diameter above water: F = 1/2 rho_air cs ch A V10^2
      - {area: 18.0, centre: [0, 0, 1.5], cs: 0.8, ch: 1.0}
line_types:
  - name: chain
    diameter: 0.1                 # [m] hydrodynamic diameter
    mass_per_length: 60           # [kg/m] in air
    ea: 5.0e8                     # [N]
    ei: 0                         # [N m^2]
    mbl: 3.0e6                    # [N] minimum breaking load (safety factors)
    cd: 1.2
    ca: 1.0
lines:
  - name: chain1
    segments: [{type: chain, length: 170, elements: 17}]
    end_a: {anchor: [150, 0, -50]}
    end_b: {body: buoy, point: [3, 0, -8]}
    seabed: {stiffness: 2.0e4}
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
  frequency:
    omega: {min: 0.05, max: 2.0, n: 60}   # [rad/s]
    headings_deg: [0]
    mooring: lines                # lines | matrix | none | auto: FE chains linearised at the moored equilibrium
