# The demo with lithification (Hardy 2018, section 5 (e): "allowing elements to have or develop
# cohesion or bonding after a given amount of time or burial depth"): at the end of every
# package's settle pause, each disc 100 ka old or more, or buried 300 m or more below the
# surface, lithifies and bonds to every lithified disc within 1 m of touching (tensile and shear
# strength 1e8 N per m, about four disc weights; illustrative, not calibrated). So the delta's
# older core stiffens while its young front avalanches as before. Otherwise
# examples/scenes/demo.yaml (coarse resolution, ~1-2 minutes on 2 cores). Each snapshot's
# `lithified` dataset flags the lithified discs; tools/plot_delta.py greys them, gives the
# lithified fraction and marks the bonds broken since the previous snapshot.
# Units: lengths m, geological time ka, rates m/ka, model time s, forces N per m. x to the right,
# z up; sea level starts at 0, basin floor at -80 m.
description: >-
  Demo with lithification: Hardy (2018) Exp 1 at coarse resolution; discs bond to their lithified
  neighbours from 100 ka of age or 300 m of burial.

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
  placement: shoreline
  direction: 1

time:
  duration_ka: 500
  model_seconds_per_ka: 6              # Exp 1: 79.488
  settle_model_seconds: 3              # Exp 1: 5
  output_ka: [100, 200, 300, 400, 500]
  packet_ka: 40

lithification:
  age_ka: 100                  # a disc this old lithifies ...
  burial_depth_m: 300          # ... or one buried this deep below the surface
  bond:
    tensile_strength: 1.0e8    # N per m
    shear_strength: 1.0e8      # N per m
    max_gap_m: 1.0
