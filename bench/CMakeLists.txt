# Benchmarks. bench_scene_a: the Scene A kernel benchmark (settled 20k-disc pile, see README.md);
# run it side by side with the LAMMPS peer through run_scene_a.sh.
add_executable(bench_scene_a scene_a.c)
target_link_libraries(bench_scene_a PRIVATE sedem m)
target_compile_options(bench_scene_a PRIVATE -Wall -Wextra)
