# tool: coral-static   (the template test runs the line statics; the study runs coral-sim and coral-decay)
# CORAL template: the seed truss spar of Yang (2009), chapter 4, fully coupled for coral-sim,
# coral-decay and coral-static: the base case of the tensioner study (templates/studies/tensioner.yaml,
# tensioner_demo.yaml) and the acceptance case of tensioners and keel guides on riser nodes.
#   coral-sim templates/seed_spar_coupled.yaml -o out/spar           # 3-hour 100-year storm
#   coral-sim templates/seed_spar_coupled.yaml --set analysis.time.sea_state=1000yr \
#             --set "connectors[0].model=linear" ...                 # (the study sets all eight)
#   coral-decay templates/seed_spar_coupled.yaml -o out/decay        # free decays (analysis.decay)
#
# Model (every value from tables 4.1-4.5 unless marked; data choices C4-x in doc/case-studies.md):
#   hull     the seed spar of templates/seed_spar_wamit.yaml: the coral-hydro database data/spar
#            (added mass, radiation damping by convolution of its retardation functions, first-order
#            excitation, mean drift, hydrostatics) with the Morison members for drag only (the
#            database route; the Morison-inertia model of seed_spar.yaml is the fallback). The
#            equivalent mooring/riser matrix of seed_spar.yaml (A8) is gone: lines and
#            connectors below carry it.
#            Vertical balance (C4-12): buoyancy = the nominal 47,759 t of table 4.1, i.e. the hull
#            weight 41,772.7 t plus the riser and mooring pulls (C4-1); the generated database has
#            no displaced volume of its own, so `hst_includes_weight: {mass, cog: [0,0,0]}` states
#            the buoyancy and removes nothing from its hydrostatic stiffness; linear_stiffness
#            corrects the roll/pitch buoyancy moment to the table's buoyancy and centre (z_B -57.9 m).
#   mooring  9 chain-wire-chain lines of table 4.2 (anchor chain 106.7 m, wire 1377.6 m, fairlead
#            chain 209.1 m), FE lines 3 + 14 + 3 elements; fairleads 14.3 m from the axis at 60 m
#            depth, three groups at 0/120/240 deg +- 5 deg, anchors at 1400 m radius (C4-14: the
#            dissertation gives neither); about 2.0 MN vertical pull per line.
#   risers   8 TTRs of table 4.3 (D 0.34 m, EA 5.52e6 kN, EI 5.91e4 kN m^2, Wdry 547.7 kg/m,
#            Wwet 320 kg/m, Ci 2.1, Cd 2.4) as FE lines pinned at the wellheads on the seabed,
#            through keel guides at the keel (z = -163.4 m), tensioned at the tensioner deck
#            (z = +20 m) on a 4.58 m ring in the centre well (C4-13); lengths cut so that the
#            riser top sits at the tensioner point under T0 (zero stroke at rest).
#   tensioners connectors[0..7] = ttr1_tensioner .. ttr8_tensioner: hydro-pneumatic, T0 = 5248.9 kN,
#            z0 = 25 ft, n = 1.1 (C4-5), friction 0.025 (the dissertation's mu), stroke limits
#            +-12.5 ft with a stopper spring; model: linear is 757.75 kN/m + 518.1 kN s/m (C4-5).
#            friction_width 0.1 m/s (C4-17): the regularisation width of the Coulomb friction must
#            be resolved by the 0.1 s step; with the 0.01 m/s default the coupled Newton cycles at
#            stroke reversals (the 100yr run stopped at 63.8 s), with 0.05 m/s the 1000yr nonlinear
#            run stopped at 335 s; 0.1 m/s runs all three storms. Cost: the friction work per cycle
#            is 98 % of Coulomb friction at a stroke-velocity amplitude of 1 m/s, 95 % at 0.5 m/s,
#            81 % at 0.2 m/s (doc/drafts/connectors-robustness.md).
#   keel guides connectors[8..15] = ttr1_keel .. ttr8_keel: no gap, contact stiffness 1e8 N/m
#            (assumed), stick-slip friction mu_d 0.3 / mu_s 0.5 with no preload (dissertation §4.5).
#   sea states 10yr / 100yr / 1000yr of table 4.5 (JONSWAP, API wind, current profiles), collinear, 0 deg.
# Units: plain numbers are SI; strings may carry units ("12.5 ft").
coral: 1
name: seed-spar-coupled
environment:
  water_depth: 914.4            # [m] 3,000 ft
  water_density: 1025           # [kg/m^3]
  gravity: 9.80665              # [m/s^2]
  air_density: 1.225            # [kg/m^3]
  sea_states:                   # table 4.5, waves, wind and current collinear at 0 deg
    - name: 10yr
      waves: {spectrum: jonswap, hs: 7.59, tp: 11.9, gamma: 2.4, heading_deg: 0}
      wind: {spectrum: api, speed: 26.18, reference_height: 10, heading_deg: 0}
      current:
        heading_deg: 0
        profile: [[0.0, 0.79], [29.99, 0.60], [60.01, 0.29], [90.0, 0.10], [914.36, 0.10]]
    - name: 100yr
      waves: {spectrum: jonswap, hs: 12.19, tp: 14.0, gamma: 2.4, heading_deg: 0}
      wind: {spectrum: api, speed: 41.82, reference_height: 10, heading_deg: 0}
      current:
        heading_deg: 0
        profile: [[0.0, 1.50], [29.99, 1.15], [60.01, 0.56], [90.0, 0.10], [914.36, 0.10]]
    - name: 1000yr
      waves: {spectrum: jonswap, hs: 15.57, tp: 15.6, gamma: 3.0, heading_deg: 0}
      wind: {spectrum: api, speed: 45.22, reference_height: 10, heading_deg: 0}
      current:
        heading_deg: 0
        profile: [[0.0, 2.50], [5.0, 2.50], [24.99, 1.19], [50.02, 1.12], [80.49, 0.74], [100.0, 0.31],
                  [150.02, 0.29], [300.0, 0.27], [914.36, 0.0]]
bodies:
  - name: spar
    position: [0, 0, 0]           # reference point: MWL on the hull axis [m]
    orientation_deg: [0, 0, 0]
    mass: "41772.7 t"             # hull + topsides, table 4.1
    centre_of_gravity: [0, 0, -68.9]   # [m] body frame, table 4.1
    radii_of_gyration: [40.0, 40.0, 12.0]   # [m] about the CoG (seed_spar.yaml A6)
    hydrodynamics:
      wamit:
        path: ../data/spar/spar   # generated by coral-hydro from templates/hydro_spar.yaml
        ulen: 1.0
        hst_includes_weight: {mass: "47759 t", cog: [0, 0, 0]}   # C4-12: buoyancy 47,759 t; no weight term in the file
    linear_stiffness:             # C4-12: roll/pitch buoyancy moment of 47,759 t at z_B = -57.9 m (table 4.1)
      - [0, 0, 0, 0, 0, 0]        # instead of the generated geometry's 43,284 m^3 at -61.5 m [N m/rad]
      - [0, 0, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0]
      - [0, 0, 0, -5.04e8, 0, 0]
      - [0, 0, 0, 0, -5.04e8, 0]
      - [0, 0, 0, 0, 0, 0]
    morison_members:              # drag only (the database holds inertia, radiation and hydrostatics)
      - {name: hard_tank, end_a: [0, 0, 15.0], end_b: [0, 0, -68.9], diameter: 28.6, inner_diameter: 14.44,
         cd: 0.6, ca: 1.0, buoyancy: false, loads: drag, elements: 24}
      - {name: leg1, end_a: [10.1, 10.1, -68.9], end_b: [10.1, 10.1, -151.2], diameter: 3.0, cd: 1.0, ca: 1.0,
         buoyancy: false, loads: drag, elements: 12}
      - {name: leg2, end_a: [-10.1, 10.1, -68.9], end_b: [-10.1, 10.1, -151.2], diameter: 3.0, cd: 1.0, ca: 1.0,
         buoyancy: false, loads: drag, elements: 12}
      - {name: leg3, end_a: [-10.1, -10.1, -68.9], end_b: [-10.1, -10.1, -151.2], diameter: 3.0, cd: 1.0, ca: 1.0,
         buoyancy: false, loads: drag, elements: 12}
      - {name: leg4, end_a: [10.1, -10.1, -68.9], end_b: [10.1, -10.1, -151.2], diameter: 3.0, cd: 1.0, ca: 1.0,
         buoyancy: false, loads: drag, elements: 12}
      - {name: heave_plate1, end_a: [0, 0, -96.0], end_b: [0, 0, -96.3], diameter: 1.0, cd: 0.0, ca: 0.0,
         end_plate: {area: 654.2, ca: 2.5, cd: 4.0}, buoyancy: false, loads: drag, elements: 1}
      - {name: heave_plate2, end_a: [0, 0, -123.4], end_b: [0, 0, -123.7], diameter: 1.0, cd: 0.0, ca: 0.0,
         end_plate: {area: 654.2, ca: 2.5, cd: 4.0}, buoyancy: false, loads: drag, elements: 1}
      - {name: keel_tank, end_a: [0, 0, -151.2], end_b: [0, 0, -163.4], width: 28.6, height: 28.6, inner_diameter: 14.44,
         cd: 1.2, ca: 1.0, end_plate: {area: 654.2, ca: 2.5, cd: 2.0}, buoyancy: false, loads: drag, elements: 4}
    wind_areas:
      - {area: 2921, centre: [0, 0, 36.5], cs: 1.0, ch: 1.0}    # topsides, table 4.1
line_types:                     # table 4.2 (mooring) and 4.3 (riser); C_a = C_i - 1
  - {name: chain, diameter: 0.146, mass_per_length: 445.8, wet_weight: "385.3 kgf/m", ea: "8.05e5 kN", ei: 0.0,
     cd: 2.4, ca: 1.1, cd_axial: 0.4, ca_axial: 0.0}     # cd_axial assumed (not in the table)
  - {name: wire, diameter: 0.133, mass_per_length: 88.6, wet_weight: "80.1 kgf/m", ea: "1.64e6 kN", ei: 0.0,
     cd: 1.3, ca: 1.0, cd_axial: 0.1, ca_axial: 0.0}     # cd_axial assumed
  - {name: riser, diameter: 0.340, mass_per_length: 547.7, wet_weight: "320.0 kgf/m", ea: "5.52e6 kN",
     ei: "5.91e4 kN*m^2", cd: 2.4, ca: 1.1, cd_axial: 0.0, ca_axial: 0.0}
     # C4-13: Wwet 320 kg/m < the bare pipe's 547.7 - 93.1 = 454.6 kg/m, so the table's riser carries
     # buoyancy (displaced area 0.2222 m^2 from Wdry - Wwet); the contents are taken as included in
     # Wdry/Wwet (the table gives no bore or fluid), so no internal fluid is added on top.
lines:
  - name: mooring1                 # heading -5 deg
    segments:
      - {type: chain, length: 106.7, elements: 3}    # anchor chain
      - {type: wire, length: 1377.6, elements: 14}
      - {type: chain, length: 209.1, elements: 3}    # fairlead chain
    end_a: {anchor: [1394.673, -122.018, -914.4]}
    end_b: {body: spar, point: [14.246, -1.246, -60.0]}
    seabed: {stiffness: 1.0e5, damping: 1.5e4}
  - name: mooring2                 # heading 0 deg
    segments:
      - {type: chain, length: 106.7, elements: 3}    # anchor chain
      - {type: wire, length: 1377.6, elements: 14}
      - {type: chain, length: 209.1, elements: 3}    # fairlead chain
    end_a: {anchor: [1400, 0, -914.4]}
    end_b: {body: spar, point: [14.3, 0, -60.0]}
    seabed: {stiffness: 1.0e5, damping: 1.5e4}
  - name: mooring3                 # heading 5 deg
    segments:
      - {type: chain, length: 106.7, elements: 3}    # anchor chain
      - {type: wire, length: 1377.6, elements: 14}
      - {type: chain, length: 209.1, elements: 3}    # fairlead chain
    end_a: {anchor: [1394.673, 122.018, -914.4]}
    end_b: {body: spar, point: [14.246, 1.246, -60.0]}
    seabed: {stiffness: 1.0e5, damping: 1.5e4}
  - name: mooring4                 # heading 115 deg
    segments:
      - {type: chain, length: 106.7, elements: 3}    # anchor chain
      - {type: wire, length: 1377.6, elements: 14}
      - {type: chain, length: 209.1, elements: 3}    # fairlead chain
    end_a: {anchor: [-591.666, 1268.831, -914.4]}
    end_b: {body: spar, point: [-6.043, 12.96, -60.0]}
    seabed: {stiffness: 1.0e5, damping: 1.5e4}
  - name: mooring5                 # heading 120 deg
    segments:
      - {type: chain, length: 106.7, elements: 3}    # anchor chain
      - {type: wire, length: 1377.6, elements: 14}
      - {type: chain, length: 209.1, elements: 3}    # fairlead chain
    end_a: {anchor: [-700, 1212.436, -914.4]}
    end_b: {body: spar, point: [-7.15, 12.384, -60.0]}
    seabed: {stiffness: 1.0e5, damping: 1.5e4}
  - name: mooring6                 # heading 125 deg
    segments:
      - {type: chain, length: 106.7, elements: 3}    # anchor chain
      - {type: wire, length: 1377.6, elements: 14}
      - {type: chain, length: 209.1, elements: 3}    # fairlead chain
    end_a: {anchor: [-803.007, 1146.813, -914.4]}
    end_b: {body: spar, point: [-8.202, 11.714, -60.0]}
    seabed: {stiffness: 1.0e5, damping: 1.5e4}
  - name: mooring7                 # heading 235 deg
    segments:
      - {type: chain, length: 106.7, elements: 3}    # anchor chain
      - {type: wire, length: 1377.6, elements: 14}
      - {type: chain, length: 209.1, elements: 3}    # fairlead chain
    end_a: {anchor: [-803.007, -1146.813, -914.4]}
    end_b: {body: spar, point: [-8.202, -11.714, -60.0]}
    seabed: {stiffness: 1.0e5, damping: 1.5e4}
  - name: mooring8                 # heading 240 deg
    segments:
      - {type: chain, length: 106.7, elements: 3}    # anchor chain
      - {type: wire, length: 1377.6, elements: 14}
      - {type: chain, length: 209.1, elements: 3}    # fairlead chain
    end_a: {anchor: [-700, -1212.436, -914.4]}
    end_b: {body: spar, point: [-7.15, -12.384, -60.0]}
    seabed: {stiffness: 1.0e5, damping: 1.5e4}
  - name: mooring9                 # heading 245 deg
    segments:
      - {type: chain, length: 106.7, elements: 3}    # anchor chain
      - {type: wire, length: 1377.6, elements: 14}
      - {type: chain, length: 209.1, elements: 3}    # fairlead chain
    end_a: {anchor: [-591.666, -1268.831, -914.4]}
    end_b: {body: spar, point: [-6.043, -12.96, -60.0]}
    seabed: {stiffness: 1.0e5, damping: 1.5e4}
  - name: ttr1
    segments:
      - {type: riser, length: 750.531, elements: 15}   # wellhead to the keel guide (C4-13)
      - {type: riser, length: 183.237, elements: 6}    # keel guide to the tensioner deck
    end_a: {pinned: [3.239, 3.239, -914.4]}          # pinned at the wellhead (flex joint without stiffness)
    end_b: {body: spar, point: [3.239, 3.239, 20.0]}   # the tensioned end: node B of ttr1_tensioner
  - name: ttr2
    segments:
      - {type: riser, length: 750.531, elements: 15}   # wellhead to the keel guide (C4-13)
      - {type: riser, length: 183.237, elements: 6}    # keel guide to the tensioner deck
    end_a: {pinned: [0, 4.58, -914.4]}          # pinned at the wellhead (flex joint without stiffness)
    end_b: {body: spar, point: [0, 4.58, 20.0]}   # the tensioned end: node B of ttr2_tensioner
  - name: ttr3
    segments:
      - {type: riser, length: 750.531, elements: 15}   # wellhead to the keel guide (C4-13)
      - {type: riser, length: 183.237, elements: 6}    # keel guide to the tensioner deck
    end_a: {pinned: [-3.239, 3.239, -914.4]}          # pinned at the wellhead (flex joint without stiffness)
    end_b: {body: spar, point: [-3.239, 3.239, 20.0]}   # the tensioned end: node B of ttr3_tensioner
  - name: ttr4
    segments:
      - {type: riser, length: 750.531, elements: 15}   # wellhead to the keel guide (C4-13)
      - {type: riser, length: 183.237, elements: 6}    # keel guide to the tensioner deck
    end_a: {pinned: [-4.58, 0, -914.4]}          # pinned at the wellhead (flex joint without stiffness)
    end_b: {body: spar, point: [-4.58, 0, 20.0]}   # the tensioned end: node B of ttr4_tensioner
  - name: ttr5
    segments:
      - {type: riser, length: 750.531, elements: 15}   # wellhead to the keel guide (C4-13)
      - {type: riser, length: 183.237, elements: 6}    # keel guide to the tensioner deck
    end_a: {pinned: [-3.239, -3.239, -914.4]}          # pinned at the wellhead (flex joint without stiffness)
    end_b: {body: spar, point: [-3.239, -3.239, 20.0]}   # the tensioned end: node B of ttr5_tensioner
  - name: ttr6
    segments:
      - {type: riser, length: 750.531, elements: 15}   # wellhead to the keel guide (C4-13)
      - {type: riser, length: 183.237, elements: 6}    # keel guide to the tensioner deck
    end_a: {pinned: [0, -4.58, -914.4]}          # pinned at the wellhead (flex joint without stiffness)
    end_b: {body: spar, point: [0, -4.58, 20.0]}   # the tensioned end: node B of ttr6_tensioner
  - name: ttr7
    segments:
      - {type: riser, length: 750.531, elements: 15}   # wellhead to the keel guide (C4-13)
      - {type: riser, length: 183.237, elements: 6}    # keel guide to the tensioner deck
    end_a: {pinned: [3.239, -3.239, -914.4]}          # pinned at the wellhead (flex joint without stiffness)
    end_b: {body: spar, point: [3.239, -3.239, 20.0]}   # the tensioned end: node B of ttr7_tensioner
  - name: ttr8
    segments:
      - {type: riser, length: 750.531, elements: 15}   # wellhead to the keel guide (C4-13)
      - {type: riser, length: 183.237, elements: 6}    # keel guide to the tensioner deck
    end_a: {pinned: [4.58, 0, -914.4]}          # pinned at the wellhead (flex joint without stiffness)
    end_b: {body: spar, point: [4.58, 0, 20.0]}   # the tensioned end: node B of ttr8_tensioner
connectors:                     # [0..7] tensioners (the study switches their model), [8..15] keel guides
  - {name: ttr1_tensioner, type: tensioner, body: spar, point: [3.239, 3.239, 20.0], axis: [0, 0, 1], line: ttr1,
     model: nonlinear, nominal_tension: "5248.9 kN", accumulator_length: "25 ft", gas_exponent: 1.1, count: 1,
     friction: 0.025, friction_width: 0.1, stroke_limits: ["-12.5 ft", "12.5 ft"], stopper: {law: linear, stiffness: 1.0e9},
     linear: {stiffness: 757.75e3, damping: 518.1e3}}
  - {name: ttr2_tensioner, type: tensioner, body: spar, point: [0, 4.58, 20.0], axis: [0, 0, 1], line: ttr2,
     model: nonlinear, nominal_tension: "5248.9 kN", accumulator_length: "25 ft", gas_exponent: 1.1, count: 1,
     friction: 0.025, friction_width: 0.1, stroke_limits: ["-12.5 ft", "12.5 ft"], stopper: {law: linear, stiffness: 1.0e9},
     linear: {stiffness: 757.75e3, damping: 518.1e3}}
  - {name: ttr3_tensioner, type: tensioner, body: spar, point: [-3.239, 3.239, 20.0], axis: [0, 0, 1], line: ttr3,
     model: nonlinear, nominal_tension: "5248.9 kN", accumulator_length: "25 ft", gas_exponent: 1.1, count: 1,
     friction: 0.025, friction_width: 0.1, stroke_limits: ["-12.5 ft", "12.5 ft"], stopper: {law: linear, stiffness: 1.0e9},
     linear: {stiffness: 757.75e3, damping: 518.1e3}}
  - {name: ttr4_tensioner, type: tensioner, body: spar, point: [-4.58, 0, 20.0], axis: [0, 0, 1], line: ttr4,
     model: nonlinear, nominal_tension: "5248.9 kN", accumulator_length: "25 ft", gas_exponent: 1.1, count: 1,
     friction: 0.025, friction_width: 0.1, stroke_limits: ["-12.5 ft", "12.5 ft"], stopper: {law: linear, stiffness: 1.0e9},
     linear: {stiffness: 757.75e3, damping: 518.1e3}}
  - {name: ttr5_tensioner, type: tensioner, body: spar, point: [-3.239, -3.239, 20.0], axis: [0, 0, 1], line: ttr5,
     model: nonlinear, nominal_tension: "5248.9 kN", accumulator_length: "25 ft", gas_exponent: 1.1, count: 1,
     friction: 0.025, friction_width: 0.1, stroke_limits: ["-12.5 ft", "12.5 ft"], stopper: {law: linear, stiffness: 1.0e9},
     linear: {stiffness: 757.75e3, damping: 518.1e3}}
  - {name: ttr6_tensioner, type: tensioner, body: spar, point: [0, -4.58, 20.0], axis: [0, 0, 1], line: ttr6,
     model: nonlinear, nominal_tension: "5248.9 kN", accumulator_length: "25 ft", gas_exponent: 1.1, count: 1,
     friction: 0.025, friction_width: 0.1, stroke_limits: ["-12.5 ft", "12.5 ft"], stopper: {law: linear, stiffness: 1.0e9},
     linear: {stiffness: 757.75e3, damping: 518.1e3}}
  - {name: ttr7_tensioner, type: tensioner, body: spar, point: [3.239, -3.239, 20.0], axis: [0, 0, 1], line: ttr7,
     model: nonlinear, nominal_tension: "5248.9 kN", accumulator_length: "25 ft", gas_exponent: 1.1, count: 1,
     friction: 0.025, friction_width: 0.1, stroke_limits: ["-12.5 ft", "12.5 ft"], stopper: {law: linear, stiffness: 1.0e9},
     linear: {stiffness: 757.75e3, damping: 518.1e3}}
  - {name: ttr8_tensioner, type: tensioner, body: spar, point: [4.58, 0, 20.0], axis: [0, 0, 1], line: ttr8,
     model: nonlinear, nominal_tension: "5248.9 kN", accumulator_length: "25 ft", gas_exponent: 1.1, count: 1,
     friction: 0.025, friction_width: 0.1, stroke_limits: ["-12.5 ft", "12.5 ft"], stopper: {law: linear, stiffness: 1.0e9},
     linear: {stiffness: 757.75e3, damping: 518.1e3}}
  - {name: ttr1_keel, type: keel_guide, body: spar, point: [3.239, 3.239, -163.4], line: ttr1, at: 750.531,
     gap: 0.0, stiffness: 1.0e8, preload: 0, mu: 0.3, mu_static: 0.5, friction_model: stick-slip}
  - {name: ttr2_keel, type: keel_guide, body: spar, point: [0, 4.58, -163.4], line: ttr2, at: 750.531,
     gap: 0.0, stiffness: 1.0e8, preload: 0, mu: 0.3, mu_static: 0.5, friction_model: stick-slip}
  - {name: ttr3_keel, type: keel_guide, body: spar, point: [-3.239, 3.239, -163.4], line: ttr3, at: 750.531,
     gap: 0.0, stiffness: 1.0e8, preload: 0, mu: 0.3, mu_static: 0.5, friction_model: stick-slip}
  - {name: ttr4_keel, type: keel_guide, body: spar, point: [-4.58, 0, -163.4], line: ttr4, at: 750.531,
     gap: 0.0, stiffness: 1.0e8, preload: 0, mu: 0.3, mu_static: 0.5, friction_model: stick-slip}
  - {name: ttr5_keel, type: keel_guide, body: spar, point: [-3.239, -3.239, -163.4], line: ttr5, at: 750.531,
     gap: 0.0, stiffness: 1.0e8, preload: 0, mu: 0.3, mu_static: 0.5, friction_model: stick-slip}
  - {name: ttr6_keel, type: keel_guide, body: spar, point: [0, -4.58, -163.4], line: ttr6, at: 750.531,
     gap: 0.0, stiffness: 1.0e8, preload: 0, mu: 0.3, mu_static: 0.5, friction_model: stick-slip}
  - {name: ttr7_keel, type: keel_guide, body: spar, point: [3.239, -3.239, -163.4], line: ttr7, at: 750.531,
     gap: 0.0, stiffness: 1.0e8, preload: 0, mu: 0.3, mu_static: 0.5, friction_model: stick-slip}
  - {name: ttr8_keel, type: keel_guide, body: spar, point: [4.58, 0, -163.4], line: ttr8, at: 750.531,
     gap: 0.0, stiffness: 1.0e8, preload: 0, mu: 0.3, mu_static: 0.5, friction_model: stick-slip}
analysis:
  frequency:                    # coral-rao on this case; the database grid limits it
    omega: {min: 0.02, max: 2.0, n: 200}    # [rad/s]
    headings_deg: [0]
    mooring: lines              # FE lines linearised at the moored equilibrium, added to linear_stiffness (C4-12)
    drag_linearisation: {tolerance: 1.0e-3, max_iterations: 50}
  time:
    sea_state: 100yr            # the storm of a plain run; the study sets each hurricane
    duration: 10800             # [s] 3 hours
    dt: 0.1                     # [s] bodies, lines and connectors together
    ramp: 200                   # [s] half-cosine ramp; excluded from statistics and spectra
    seed: 1                     # the same sea for every compared variant
    wave_grid: {omega_min: 0.2, omega_max: 2.0, method: equal-energy, n: 200}   # [rad/s]; C4-15
  simulation:
    initial: static             # start from the static equilibrium of hull, lines and connectors
    radiation: convolution      # retardation functions of data/spar (kernel ~100 s)
    output_interval: 0.5        # [s] rows of timeseries.csv
    checkpoint_interval: 1800   # [s]
  decay:                        # coral-decay: heave and pitch as in figs. 4.7-4.8 (the study sets its own tests)
    static_equilibrium: true
    radiation: convolution
    drag: true
    min_amplitude_ratio: 0.01
    drift_correction: true      # surge and pitch are coupled
    tests:
      - {body: spar, dof: surge, force: "1000 kN", duration: 3000, dt: 0.5}   # released from the static offset (C4-16)
      - {body: spar, dof: heave, force: "44482 kN", duration: 400, dt: 0.1}
      - {body: spar, dof: pitch, force: "271150 kN*m", duration: 600, dt: 0.1}
outputs:
  points:
    - {name: topsides_cog, body: spar, point: [0, 0, 35.9]}   # table 4.1 topsides VCG
    - {name: keel, body: spar, point: [0, 0, -163.4]}
