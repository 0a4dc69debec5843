# Benchmarks. bench_scene_a: the Scene A kernel benchmark (settled 20k-disc pile, see README.md);
# run it side by side with the LAMMPS peer through run_scene_a.sh.
add_executable(bench_scene_a scene_a.c)
target_link_libraries(bench_scene_a PRIVATE sedem m)
target_compile_options(bench_scene_a PRIVATE -Wall -Wextra)
# The packed layer of the N sweep starts near equilibrium: no neighbour rebuild, no disc lost and
# overlaps well under 1% of a radius while it is timed (a correctness check, not a timing).
add_test(NAME bench_layer_starts_at_rest
         COMMAND bench_scene_a --layer 5000 --warmup 20 --steps 500 --threads 1)
set_tests_properties(bench_layer_starts_at_rest PROPERTIES
  PASS_REGULAR_EXPRESSION "rebuilds=0 rebuilds_total=1 max_overlap_ratio=0\\.00[0-9]+ [^\n]* lost=0 ")
