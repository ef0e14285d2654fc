"""Regenerate the seed's learning-cost comparisons from real runs.

Usage: ``python -m benchmarks.seed_tables [--quick] [--no-deictic]
[--tables 5.6,5.33] [--seed S] [--max-actions N] [--out DIR] [--workers N]
[--engine process|ray] [--address ADDR]``.

For Tables 5.6, 5.13, 5.18, 5.23, 5.27, 5.33, section 1.1.6's two-room run and
section 5.8.5 it runs every column (Q-learning, R-max, the deictic learner's basic,
memory and reversing versions) and prints a markdown table per seed table: our figure
beside the seed's and the ratio ours / seed, for physical actions, episodes and the
metric in days (1 s per physical action, 10 s per episode). A cell that could not be
run says ``n/a`` and why. The seed's own figures come from ``seed_figures.py``; every
other number comes from a run made here. ``--out`` also writes ``seed_tables.md``,
``seed_tables.json`` and ``seed_metric.png`` (the metric per task and algorithm on a
log scale, after Figures 6.1 and 7.1). ``--quick`` uses the reduced start sets of
:func:`learner.baselines.starts.start_sets`. Every cell is an independent job of
:mod:`deictic.runner` (``--workers``, default the machine's cores; ``--engine ray``);
the tables do not depend on how the cells were spread.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Any

from benchmarks.seed_figures import MINUTES_PER_DAY, TABLES, Column, Table
from deictic.baseline_runs import run_baseline
from deictic.runner import ENGINES, Job, default_workers, run_jobs
from learner.baselines import BASELINES
from learner.baselines.protocol import Budget
from learner.errors import LearnerError
from worlds.errors import WorldError
from worlds.registry import get_world

#: Default action budget of one baseline run (about six times the seed's largest, 10.5 M).
DEFAULT_MAX_ACTIONS = 60_000_000

Cell = dict[str, Any]


def deictic_learner() -> Any:
    """Return ``learner.learn.learn`` and ``LearnOptions`` if the deictic learner exists."""
    try:
        from learner.learn import learn
        from learner.options import LearnOptions
    except ImportError:
        return None
    return learn, LearnOptions


def run_cell(table: Table, column: Column, args: argparse.Namespace) -> Cell:
    """Run one column; return its figures or ``{"na": reason}``."""
    began = time.perf_counter()
    try:
        world = get_world(table.world)
        if column.algo in BASELINES:
            stats = run_baseline(
                world,
                column.algo,
                column.variant,
                seed=args.seed,
                budget=Budget(max_actions=args.max_actions),
                quick=args.quick,
            )
        else:
            stats = _run_deictic(world, column, args)
    except (LearnerError, WorldError) as error:
        return {"na": str(error).splitlines()[0]}
    if "na" in stats:
        return stats
    return {
        "actions": stats["physical_actions"],
        "episodes": stats["episodes"],
        "days": stats["metric_minutes"] / MINUTES_PER_DAY,
        "wall_seconds": round(time.perf_counter() - began, 2),
        "actions_per_second": stats.get("actions_per_second"),
        "start_sets": [f"{p['label']} ({p['starts']:,} starts)" for p in stats.get("parts", ())],
    }


def _run_deictic(world: Any, column: Column, args: argparse.Namespace) -> dict[str, Any]:
    if args.no_deictic:
        return {"na": "deictic learner not run (--no-deictic)"}
    found = deictic_learner()
    if found is None:
        return {"na": "deictic learner not available"}
    learn, options = found
    examples = [world.figure_5_1()] if column.examples == "figure-5.1" else None
    result = learn(world, column.variant, options(algo=column.algo), examples=examples)
    return result.stats()


def format_table(table: Table, cells: list[Cell]) -> str:
    """Return one seed table as markdown: ours, seed and ratio per figure."""
    sets = [
        f"{column.title}: {'; '.join(cell['start_sets'])}.  "
        for column, cell in zip(table.columns, cells, strict=True)
        if cell.get("start_sets")
    ]
    lines = [
        f"### {table.name}: {table.task}",
        "",
        *sets,
        *([""] if sets else []),
        "| algorithm | actions (ours) | actions (seed) | ratio | episodes (ours) | "
        "episodes (seed) | ratio | metric days (ours) | metric days (seed) | ratio |",
        "|---" * 10 + "|",
    ]
    for column, cell in zip(table.columns, cells, strict=True):
        seed = column.seed
        if "na" in cell:
            seeds = (_number(seed.actions), _number(seed.episodes), _days(seed.days))
            lines.append(
                f"| {column.title} | n/a: {cell['na']} | {seeds[0]} | | | {seeds[1]} | | | "
                f"{seeds[2]} | |"
            )
            continue
        lines.append(
            f"| {column.title} | {_number(cell['actions'])} | {_number(seed.actions)} | "
            f"{_ratio(cell['actions'], seed.actions)} | {_number(cell['episodes'])} | "
            f"{_number(seed.episodes)} | {_ratio(cell['episodes'], seed.episodes)} | "
            f"{_days(cell['days'])} | {_days(seed.days)} | {_ratio(cell['days'], seed.days)} |"
        )
    return "\n".join(lines) + "\n"


def _number(value: int | None) -> str:
    return "–" if value is None else f"{value:,}"


def _days(value: float | None) -> str:
    return "–" if value is None else f"{value:.3g}"


def _ratio(ours: float, seed: float | None) -> str:
    return "–" if not seed else f"{ours / seed:.3g}"


def plot(tables: list[Table], cells: list[list[Cell]], path: Path) -> None:
    """Bar chart of the metric (minutes, log scale) per task and algorithm; seed as marks."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    groups = ("qlearning", "rmax", "basic", "memory", "reversing")
    colours = dict(
        zip(groups, ("#c44e52", "#dd8452", "#4c72b0", "#55a868", "#8172b3"), strict=True)
    )
    figure, axes = plt.subplots(figsize=(13, 5.5))
    position, ticks, labels = 0.0, [], []
    for table, row in zip(tables, cells, strict=True):
        first = position
        for column, cell in zip(table.columns, row, strict=True):
            if "na" not in cell and cell["days"] > 0:
                minutes = cell["days"] * MINUTES_PER_DAY
                axes.bar(position, minutes, 0.8, color=colours[column.algo])
            if column.seed.days:
                axes.plot(position, column.seed.days * MINUTES_PER_DAY, "kx", markersize=7)
            position += 1
        ticks.append((first + position - 1) / 2)
        labels.append(table.world)
        position += 1
    handles = [Patch(color=colours[g], label=f"{g} (ours)") for g in groups]
    handles.append(Line2D([], [], color="k", marker="x", linestyle="", label="seed"))
    axes.set_yscale("log")
    axes.set_ylabel("training metric (minutes, log scale)")
    axes.set_xticks(ticks, labels)
    axes.set_title("Learning metric per task and algorithm (1 s per action, 10 s per episode)")
    axes.legend(
        handles=handles, ncols=6, fontsize="small", loc="upper center", bbox_to_anchor=(0.5, -0.07)
    )
    figure.tight_layout()
    figure.savefig(path, dpi=120)
    plt.close(figure)


def main(argv: list[str] | None = None) -> int:
    """Run the selected tables, print markdown, write the files of ``--out``."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="reduced start sets")
    parser.add_argument("--no-deictic", action="store_true", help="skip the deictic columns")
    parser.add_argument("--tables", help="comma-separated table numbers, e.g. 5.6,1.1.6")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--max-actions", type=int, default=DEFAULT_MAX_ACTIONS)
    parser.add_argument("--out", type=Path)
    parser.add_argument("--workers", type=int, default=default_workers())
    parser.add_argument("--engine", default="process", choices=ENGINES)
    parser.add_argument("--address", help="the Ray cluster's address (default: a local Ray)")
    args = parser.parse_args(argv)
    chosen = list(TABLES)
    if args.tables:
        wanted = set(args.tables.split(","))
        chosen = [t for t in TABLES if t.name.split()[-1] in wanted]
        if not chosen:
            valid = ", ".join(t.name.split()[-1] for t in TABLES)
            parser.error(f"--tables {args.tables!r} names no table; valid: {valid}")
    began = time.perf_counter()
    jobs = [
        Job(run_cell, (table, column, args), f"{table.name}: {column.title}")
        for table in chosen
        for column in table.columns
    ]
    done = iter(run_jobs(jobs, args.workers, args.engine, args.address, "seed tables"))
    cells = [[next(done) for _ in table.columns] for table in chosen]
    text = [format_table(table, row) for table, row in zip(chosen, cells, strict=True)]
    total = time.perf_counter() - began
    report = "\n".join(text) + f"\nTotal wall time: {total:.0f} s.\n"
    print(report, end="")
    if args.out is not None:
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "seed_tables.md").write_text(report)
        document = [
            {
                "table": t.name,
                "columns": [
                    {"title": c.title, **cell} for c, cell in zip(t.columns, row, strict=True)
                ],
            }
            for t, row in zip(chosen, cells, strict=True)
        ]
        (args.out / "seed_tables.json").write_text(json.dumps(document, indent=2) + "\n")
        plot(chosen, cells, args.out / "seed_metric.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
