# tool: coral-static
# A small moored buoy: a 6 m diameter surface-piercing cylinder (Morison members only, no
# WAMIT data) held by three catenary chains at 120 deg in 50 m of water. Moored-body statics:
#   coral-static templates/moored_buoy.yaml --moored -o out/buoy
#   coral-static templates/moored_buoy.yaml --moored --offset-direction 0 --max-force 2e5 --steps 10 -o out/buoy
#   coral-static templates/moored_buoy.yaml --moored --remove-line chain1 -o out/buoy_damaged
# Without --moored the chains are solved with their fairleads at the buoy's rest position.
coral: 1
name: moored-buoy
environment:
  water_depth: 50                 # [m] flat seabed at z = -50 m
  water_density: 1025             # [kg/m^3]
  gravity: 9.80665                # [m/s^2]
bodies:
  - name: buoy
    position: [0, 0, 0]           # [m] reference point: on the axis at the still-water line
    mass: 2.7e5                   # [kg]; buoyancy at rest 2.84 MN, weight 2.65 MN: the chains take the rest
    centre_of_gravity: [0, 0, -6] # [m] body frame (centre of buoyancy at -5 m)
    radii_of_gyration: [4, 4, 3]  # [m] about the CoG
    morison_members:
      - {name: hull, end_a: [0, 0, 3], end_b: [0, 0, -10], diameter: 6.0, cd: 0.8, ca: 1.0, buoyancy: true,
         elements: 13}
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
