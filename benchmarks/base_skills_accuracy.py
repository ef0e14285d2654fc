"""Acceptance run of the base actions: random F/L/R sequences end where the grid predicts.

Every action's end pose (ground truth from the simulator) is compared with the predicted tile
centre and heading. The predictor is the plain grid model: L and R turn by one step, F moves to
the next tile unless that tile lies outside a walled room, in which case the robot must refuse
and stay. Run it as ``python -m benchmarks.base_skills_accuracy`` (``--help`` for
the sizes); it prints a JSON summary and a markdown table.
"""

import argparse
import dataclasses
import json
import math

import numpy as np

from scenes.arena import build_arena, compile_arena, ground_truth_base_pose, tile_centre
from skills.base.actions import ACTIONS, next_grid_pose
from skills.base.mobile_base import make_mobile_base
from skills.result import SkillStatus

WALLED_ROOM_TILES: int = 5
"""Edge of the square walled room, in tiles."""

OPEN_FLOOR_TILES: int = 21
"""Edge of the square open floor, in tiles; its plane collides beyond the tagged tiles too."""


@dataclasses.dataclass
class AccuracyReport:
    """Worst errors over a batch of action sequences.

    Attributes:
        actions: Number of actions executed.
        refused: Number of F actions refused (all predicted as blocked).
        mismatches: Actions whose status differed from the prediction (refused vs done) or that
            failed.
        max_position_error: Largest distance from the predicted tile centre, in metres.
        max_heading_error_deg: Largest heading error from the predicted heading, in degrees.
    """

    actions: int = 0
    refused: int = 0
    mismatches: int = 0
    max_position_error: float = 0.0
    max_heading_error_deg: float = 0.0


def run_sequence(
    report: AccuracyReport,
    rng: np.random.Generator,
    length: int,
    walled: bool,
    turn_step_deg: float,
) -> None:
    """Runs one random action sequence from a random tile and heading and updates the report.

    Args:
        report: Report to update in place.
        rng: Source of the random start pose and actions.
        length: Number of actions.
        walled: Whether the robot is in a walled room (otherwise on an open floor).
        turn_step_deg: Angle of one L or R, 45 or 90 degrees.
    """
    size = WALLED_ROOM_TILES if walled else OPEN_FLOOR_TILES
    tile = (int(rng.integers(size)), int(rng.integers(size))) if walled else (size // 2, size // 2)
    heading_deg = float(rng.integers(360 // turn_step_deg)) * turn_step_deg
    arena = build_arena(size, size, tile, robot_heading_deg=heading_deg, outer_walls=walled)
    model, data = compile_arena(arena)
    base = make_mobile_base(model, data, tile, heading_deg, turn_step_deg)
    for action in rng.choice(ACTIONS, size=length):
        next_tile, next_heading = next_grid_pose(tile, heading_deg, str(action), turn_step_deg)
        blocked = walled and not (0 <= next_tile[0] < size and 0 <= next_tile[1] < size)
        result = base.actions.act(str(action))
        expected = SkillStatus.REFUSED if blocked else SkillStatus.DONE
        report.actions += 1
        report.refused += result.status is SkillStatus.REFUSED
        report.mismatches += result.status is not expected
        if not blocked:
            tile, heading_deg = next_tile, next_heading
        x, y, yaw = ground_truth_base_pose(model, data)
        report.max_position_error = max(
            report.max_position_error, math.dist((x, y), tile_centre(*tile))
        )
        heading_error = math.degrees(math.remainder(yaw - math.radians(heading_deg), math.tau))
        report.max_heading_error_deg = max(report.max_heading_error_deg, abs(heading_error))


def main() -> None:
    """Runs the acceptance batches and prints their summaries."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sequences", type=int, default=200, help="random sequences per case")
    parser.add_argument("--length", type=int, default=20, help="actions per sequence")
    parser.add_argument("--long", type=int, default=500, help="actions of the long drift run")
    parser.add_argument("--seed", type=int, default=0, help="seed of the numpy Generator")
    arguments = parser.parse_args()
    rng = np.random.default_rng(arguments.seed)
    rows = []
    for walled in (False, True):
        for turn_step_deg in (45.0, 90.0):
            for sequences, length in ((arguments.sequences, arguments.length), (1, arguments.long)):
                report = AccuracyReport()
                for _ in range(sequences):
                    run_sequence(report, rng, length, walled, turn_step_deg)
                rows.append(
                    {
                        "floor": "walled room" if walled else "open floor",
                        "turn_step_deg": turn_step_deg,
                        "sequences": sequences,
                        "length": length,
                        **dataclasses.asdict(report),
                    }
                )
                print(json.dumps(rows[-1]), flush=True)
    print(
        "\n| floor | step | runs x actions | refused | mismatches | max pos (mm) | max hdg (deg) |"
    )
    print("|---|---|---|---|---|---|---|")
    for row in rows:
        print(
            f"| {row['floor']} | {row['turn_step_deg']:.0f} | {row['sequences']} x {row['length']}"
            f" | {row['refused']} | {row['mismatches']} | {1000 * row['max_position_error']:.2f}"
            f" | {row['max_heading_error_deg']:.3f} |"
        )


if __name__ == "__main__":
    main()
