# The demo with mixed materials: every 80 ka, for 10 ka, the supply delivers a cohesive prodelta
# mud (interparticle friction 0.1 against the sediment's 0.3, and breakable bonds: at the end of
# each mud package's settle pause its discs bond to every mud disc within 4 m of touching, with a
# tensile and shear strength of 3e8 N per m, about ten mud discs' weight), so the delta holds thin
# cohesive mud layers that fracture as the fault moves. Otherwise examples/scenes/demo.yaml
# (coarse resolution, ~1 minute on 2 cores). Every snapshot's `material` dataset says which disc
# is which (0 sediment, 1 mud), its `bonds` block lists the intact bonds and the bonds broken since
# the previous snapshot; tools/plot_delta.py colours by deposition time and marks the breaks.
# The bond strengths are illustrative, not calibrated against a measured mud.
# Units: lengths m, geological time ka, rates m/ka, model time s, forces N per m. x to the right,
# z up.
description: >-
  Demo with a cohesive mud packet every 80 ka: Hardy (2018) Exp 1 at coarse resolution (radii x3,
  K_n 1e9, 6 model s/ka), supply material switched to bonded mud for 10 ka every 80 ka.

domain:
  min: [-3200, -2000]
  max: [7000, 1000]           # the far wall moves +500 m with 1 km of slip
gravity: [0, -9.81]
viscous_damping: 1.0e5         # kg/s per metre of thickness (as Exp 1)
effects: [viscous_damping, body_motion, strain_tracking, bonds]
threads: 2
seed: 1

materials:
  - name: sediment
    density: 2200                      # kg/m^3
    normal_stiffness: 1.0e9            # N/m per metre (Exp 1: 1e10)
    shear_stiffness: 2.857142857142857e8   # 2/7 K_n
    friction: 0.3                      # repose calibration of Exp 1 (non-rotating discs)
    normal_damping_ratio: 0
  - name: mud                          # prodelta mud: same discs, a fifth less density, weak, bonded
    density: 1800
    normal_stiffness: 1.0e9
    shear_stiffness: 2.857142857142857e8
    friction: 0.1
    normal_damping_ratio: 0
    bond:                              # stiffnesses default to the contact's (K_n, K_s)
      tensile_strength: 3.0e8          # N per m: breaks when the bond's tension reaches it
      shear_strength: 3.0e8            # N per m
      max_gap_m: 4.0                   # pairs within 4 m of touching bond (the package still settles)

bodies:
  - name: footwall                     # land at z = 0, fault face down at 60 degrees towards +x
    friction: 0.5
    polylines:
      # a landward wall holds the condensed topsets once rising sea level floods the footwall
      - [[-3000, 600], [-3000, 0], [0, 0], [866.03, -1500]]
  - name: hanging_wall                 # basin floor at -80 m from the fault face, far wall
    friction: 0.5
    polylines:
      - [[46.19, -80], [6000, -80], [6000, 600]]

fault:
  hanging_wall: hanging_wall
  trace: [0, 0]
  dip_deg: 60
  dip_direction: 1
  slip_rate:
    - {from_ka: 0, rate_m_per_ka: 2}

sea_level: {initial_m: 0, rate_m_per_ka: 0.4}

supply:
  area_m2_per_ka: 5000
  package_interval_ka: 5               # Exp 1: 1
  radius: {distribution: truncated_exponential, min_m: 18.75, max_m: 46.875, mean_m: 23.13}   # Exp 1 x 3
  material: sediment
  material_windows:                    # the packages of 80 and 85, 160 and 165, ... ka are mud
    - {material: mud, from_ka: 80, duration_ka: 10, every_ka: 80}
  placement: shoreline
  direction: 1

time:
  duration_ka: 500
  model_seconds_per_ka: 6              # Exp 1: 79.488
  settle_model_seconds: 3              # Exp 1: 5
  output_ka: [100, 200, 300, 400, 500]
  packet_ka: 40
