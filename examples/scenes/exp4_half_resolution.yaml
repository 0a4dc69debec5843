# Experiment 4 of Hardy (2018), "Novel discrete element modelling of Gilbert-type delta formation
#
# HALF RESOLUTION: exp4_slip_doubles.yaml with every radius doubled (12.5-31.25 m, mean 15.42 m): ~4x fewer
# discs and a 2x longer time step (~8x cheaper), until the performance work makes the paper's
# resolution cheap. Everything else is unchanged.
# in an active tectonic setting - first results", Basin Research, doi:10.1111/bre.12309:
# a footwall-derived Gilbert delta whose basement normal fault slip rate doubles from 2 to 4 m/ka
# at 250 ka (section 4.4, Figure 5). Otherwise identical to Experiment 1.
#
# Units: lengths m, geological time ka (1000 years), rates m/ka, model (simulated) time s.
# Coordinates: x to the right, z up; sea level starts at z = 0, the basin floor is at -80 m
# (the paper's initial bathymetry of 80 m, section 3). Key reference: docs/scene-format.md.
description: >-
  (half resolution, radii x2) Hardy (2018) Exp 4: footwall-derived Gilbert delta, 60 degree basement normal fault whose slip
  rate doubles from 2 to 4 m/ka at 250 ka, sea level rising 0.4 m/ka, 5000 m^2/ka of supply.

domain:                        # discs that leave this box are removed (m)
  min: [-3200, -2000]
  max: [7000, 1000]           # the far wall moves +500 m with 1 km of slip
gravity: [0, -9.81]            # m/s^2
viscous_damping: 1.0e5         # nu of the paper's eq. 4, kg/s per metre of thickness (the paper gives no value)
# Non-rotating discs (no `rotation`), viscous damping, moving basement blocks.
effects: [viscous_damping, body_motion, strain_tracking, cumulative_strain]
threads: 0                     # 0 = OpenMP's default
seed: 1                        # random radii of the sediment packages

materials:
  # The paper's elements: density 2200 kg/m^3 (section 3). Stiffness and friction are this
  # project's calibration (issue 3): with linear springs K_n = 1e10 N/m, non-rotating discs with
  # an interparticle mu of 0.3 stand at a repose angle of ~36 degrees, the paper's ~35 degrees
  # (bulk friction ~0.7).
  - name: sediment
    density: 2200                      # kg/m^3
    normal_stiffness: 1.0e10           # K_n, N/m per metre
    shear_stiffness: 2.857142857142857e9   # K_s = 2/7 K_n
    friction: 0.3                      # interparticle Coulomb mu
    normal_damping_ratio: 0            # no normal dashpot (effect off)

bodies:
  # Footwall: the land surface at z = 0, then the fault face from the fault trace at (0, 0)
  # down at 60 degrees towards +x (1500 / tan 60 = 866.03). Fixed.
  - name: footwall
    friction: 0.5
    polylines:
      # a landward wall holds the condensed topsets once rising sea level floods the footwall
      - [[-3000, 600], [-3000, 0], [0, 0], [866.03, -1500]]
  # Hanging wall: the basin floor at -80 m, starting on the fault face (80 / tan 60 = 46.19),
  # and a far wall at x = 6000 m. Moves down the fault.
  - name: hanging_wall
    friction: 0.5
    polylines:
      - [[46.19, -80], [6000, -80], [6000, 600]]

fault:                         # section 4.4: 60 degree dip, 2 m/ka, then 4 m/ka from 250 ka
  hanging_wall: hanging_wall   # the body that moves; the footwall stays fixed
  trace: [0, 0]                # a point of the fault at the basement surface (m)
  dip_deg: 60                  # from horizontal
  dip_direction: 1             # dips towards +x: the hanging wall moves (+cos 60, -sin 60) x slip
  slip_rate:                   # piecewise-constant slip rate along dip (m/ka)
    - {from_ka: 0, rate_m_per_ka: 2}
    - {from_ka: 250, rate_m_per_ka: 4}   # the rate doubles at 250 ka

sea_level:                     # section 3: a small regional base-level rise of c. 0.4 m/ka
  initial_m: 0
  rate_m_per_ka: 0.4

supply:                        # sections 2 and 3
  area_m2_per_ka: 5000         # c. 5000 m^2/ka of sediment (disc area)
  package_interval_ka: 1       # one package of 5000 m^2 every 1 ka
  # Radii 6.25-15.625 m with mean 7.71 m (section 3): strongly skewed to small discs, which a
  # uniform draw (mean 10.94 m) is not.
  radius:
    distribution: truncated_exponential
    min_m: 12.5
    max_m: 31.25
    mean_m: 15.42
  material: sediment
  placement: shoreline         # from the shoreline into the submarine accommodation
  direction: 1                 # the delta progrades towards +x

time:
  duration_ka: 500
  model_seconds_per_ka: 79.488     # the paper's compression: 0.46 days of model time for 500 ka
  settle_model_seconds: 5          # boundary motion pauses this long after each package
  time_step_safety: 0.3             # dt = 0.3 sqrt(m_min/K_n), as the paper-scale scenes (docs/accuracy-cost.md)
  output_ka: [100, 200, 250, 300, 400, 500]   # Figure 5 a-f (250 ka: just before the change)
  packet_ka: 40                    # deposition packets for colouring (c. 40 ka)
