"""Steps per second of singletrack.VectorEnv for n = 1, 2, 8 worlds, against one ControllerEnv
stepped in C++ in the same run, and what the Python loop costs over stepping the same vector
inside C++ (docs/PERFORMANCE.md, "Python").

    PYTHONPATH=build/python /usr/bin/python3 tests/bench/vector_env_bench.py [--steps 3000]
"""

import argparse
import time

import numpy as np

import singletrack
from singletrack import _singletrack

# Lap-v0 (content/tasks/lap.toml: the bicycle on the velodrome, 4 physics steps an action) with
# every episode from the same start and never ended by leaving the line: the baseline rides the
# very episodes the vector's worlds ride (the same physics), started again where they end.
TASK = "Singletrack/Lap-v0"
TASK_OPTIONS = {"along_m": [0.0, 0.0], "offset_m": [0.0, 0.0], "heading_deg": [0.0, 0.0],
                "speed_mps": [5.0, 5.0], "max_line_offset_m": 1e6}
THROTTLE = 0.3


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=3000, help="actions per measurement")
    parser.add_argument("--threads", type=int, default=0, help="0: one per core")
    args = parser.parse_args()

    base_s = _singletrack.controller_env_baseline(TASK, TASK_OPTIONS, THROTTLE, args.steps)
    base_rate = args.steps / base_s
    print(f"ControllerEnv (C++, one world): {base_rate:10.0f} actions/s")
    print(f"{'n':>3} {'threads':>7} {'Python loop':>14} {'C++ loop':>14} {'Python overhead':>16} "
          f"{'vs ControllerEnv':>17}")
    for n in (1, 2, 8):
        vec = singletrack.VectorEnv(n, id=TASK, threads=args.threads, **TASK_OPTIONS)
        vec.reset(seed=0)
        actions = np.zeros((n, 5))
        actions[:, 0] = THROTTLE
        vec.step(actions)  # warm
        start = time.perf_counter()
        for _ in range(args.steps):
            vec.step(actions)
        py_s = time.perf_counter() - start
        vec.reset(seed=0)
        cpp_s = vec.step_in_cpp(actions, args.steps)
        py_rate, cpp_rate = n * args.steps / py_s, n * args.steps / cpp_s
        print(f"{n:>3} {vec.threads:>7} {py_rate:>10.0f} /s {cpp_rate:>10.0f} /s "
              f"{100 * (py_s / cpp_s - 1):>15.1f}% {py_rate / base_rate:>16.2f}x")


if __name__ == "__main__":
    main()
