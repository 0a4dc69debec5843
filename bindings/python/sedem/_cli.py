"""The `sedem` console script of a pip-installed package: runs the `sedem` command installed
inside the package (sedem/_bin/sedem), with this interpreter for `sedem ensemble`."""
import os
import sys


def main():
    exe = os.path.join(os.path.dirname(os.path.abspath(__file__)), "_bin", "sedem")
    if not os.path.exists(exe):
        print("sedem: the sedem command is not installed with this package (a build-tree package: "
              "run <build>/tools/cli/sedem)", file=sys.stderr)
        return 2
    os.environ.setdefault("SEDEM_PYTHON", sys.executable)
    os.execv(exe, [exe] + sys.argv[1:])


if __name__ == "__main__":
    sys.exit(main())
