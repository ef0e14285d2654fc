"""Table 5.32 on larger stacks: is it optimal (``2**N - 1`` moves) for 1..20 boxes?

The tests stop at 12 boxes; this runs the published policy up to 20 boxes (about a
million moves) and prints, per size, the moves taken, the optimum and the seconds.

Run: ``python -m benchmarks.reference_policies_hanoi [max_boxes]``.
"""

from __future__ import annotations

import sys
import time

from learner.executor import execute
from learner.reference import reference_policy
from worlds.env import SymbolicEnv
from worlds.hanoi import Hanoi


def main(max_boxes: int = 20) -> int:
    """Print one line per stack size; return 1 if any run is not optimal."""
    failures = 0
    print("boxes  solved    moves  optimum  seconds")
    for boxes in range(1, max_boxes + 1):
        world = Hanoi(boxes)
        began = time.perf_counter()
        result = execute(reference_policy(world), SymbolicEnv(), world)
        seconds = time.perf_counter() - began
        optimal = result.solved and result.physical_actions == world.optimum()
        failures += not optimal
        print(
            f"{boxes:5d}  {result.solved!s:6}  {result.physical_actions:7d}  "
            f"{world.optimum():7d}  {seconds:7.2f}"
        )
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(int(sys.argv[1]) if len(sys.argv) > 1 else 20))
