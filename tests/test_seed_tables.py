"""benchmarks/seed_tables.py --quick: markdown beside the seed's figures, JSON and a chart."""

from __future__ import annotations

import json

from benchmarks.seed_tables import main


def test_quick_tables_put_our_runs_beside_the_seed_with_ratios(tmp_path, capsys) -> None:
    assert main(["--quick", "--no-deictic", "--tables", "5.33,5.8.5", "--out", str(tmp_path)]) == 0
    text = capsys.readouterr().out
    assert "### Table 5.33" in text and "| Q-learning |" in text and "| 135,203 |" in text
    assert "n/a: inspect is partially observable" in text
    assert "n/a: deictic learner not run (--no-deictic)" in text
    document = json.loads((tmp_path / "seed_tables.json").read_text())
    q_learning = document[0]["columns"][0]
    assert q_learning["actions"] > 0 and q_learning["episodes"] > 0
    assert (tmp_path / "seed_metric.png").read_bytes()[:4] == b"\x89PNG"
    assert (tmp_path / "seed_tables.md").read_text() == text
