# An ensemble of the demo: 3 seeds x 2 supply rates (docs/ensembles.md). About a minute on 2 cores:
#   ./build/tools/cli/sedem ensemble examples/ensembles/demo_supply.yaml --plot brink_x_m
# Results in out/ensemble_demo_supply/ (ensemble.csv, ensemble.h5, summary.csv, brink_x_m.png).
scene: ../scenes/demo.yaml
out: ../../out/ensemble_demo_supply
seeds: {first: 1, count: 3}
sweep:
  mode: cross
  keys:
    supply.area_m2_per_ka: [5000, 7500]
threads_per_member: 1
checkpoint_every_ka: 100
# cluster:                      # default: a LocalCluster of (cores / threads_per_member) workers
#   scheduler: tcp://head:8786  # or a running Dask scheduler
#   jobqueue: {kind: slurm, jobs: 6, cores: 1, memory: 2GB, walltime: "01:00:00", queue: normal}
