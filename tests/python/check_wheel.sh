#!/usr/bin/env bash
# `pip install .` in a fresh virtual environment builds sedem from the source tree (scikit-build-core
# and CMake, pyproject.toml) without the test build tree, and the installed package works on its
# own: import, a short scene run, a checkpoint, the `sedem` console script, the BMI class and the
# Landlab component (extras [bmi,landlab]); the extension finds libsedem through $ORIGIN.
#   check_wheel.sh SOURCE_DIR WORK_DIR [PYTHON]
set -euo pipefail
src=$1 work=$2 py=${3:-python3}
rm -rf "$work" && mkdir -p "$work"
"$py" -m venv "$work/venv"
# The pip build has its own build directory (build-wheel/), never the tests' build/.
"$work/venv/bin/pip" install --quiet "$src[bmi,landlab]" > "$work/pip.log" 2>&1 || { echo "check_wheel: pip install failed"; tail -40 "$work/pip.log"; exit 1; }
cd "$work"  # not the source tree: the package must come from the venv
site=$("$work/venv/bin/python" -c "import sysconfig; print(sysconfig.get_paths()['platlib'])")
readelf -d "$site"/sedem/_capi*.so | grep -q 'RUNPATH.*\$ORIGIN' || { echo "check_wheel: the extension has no \$ORIGIN RUNPATH"; exit 1; }
if readelf -d "$site"/sedem/_capi*.so | grep RUNPATH | grep -q "$src"; then echo "check_wheel: RUNPATH points into the source tree"; exit 1; fi
env -u PYTHONPATH -u LD_LIBRARY_PATH "$work/venv/bin/python" - "$src" <<'PY'
import os, sys
import numpy as np
import sedem
from sedem.bmi import BmiSedem
from sedem.landlab import DeltaFront
from landlab import RasterModelGrid

src = sys.argv[1]
assert sedem.__file__.startswith(sys.prefix), sedem.__file__
scene = os.path.join(src, "examples", "scenes", "demo.yaml")
s = sedem.Scene.from_file(scene)
s.run_until(20.0)
assert s.disc_count > 0
s.save("state.h5")
back = sedem.load("state.h5")
s.run_until(30.0)
back.run_until(30.0)
assert np.array_equal(back.positions, s.positions)
b = BmiSedem()
b.initialize(scene)
b.update()
assert b.get_current_time() == 5000.0
b.finalize()
grid = RasterModelGrid((3, 481), xy_spacing=18.75, xy_of_lower_left=(-3000.0, 0.0))
delta = DeltaFront(grid, scene)
delta.run_one_step(5000.0)
assert np.isfinite(grid.at_node["topographic__elevation"]).all()
print("wheel package works:", sedem.__version__, sedem.__file__)
PY
env -u PYTHONPATH "$work/venv/bin/sedem" --version | grep -q "^sedem " || { echo "check_wheel: the sedem console script failed"; exit 1; }
env -u PYTHONPATH "$work/venv/bin/sedem" check "$src/examples/scenes/demo.yaml" > /dev/null || { echo "check_wheel: sedem check failed"; exit 1; }
echo "check_wheel: passed"
