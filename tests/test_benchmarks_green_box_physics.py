"""``benchmarks.green_box_physics``: its figures, with nothing to count left out."""

from benchmarks.green_box_physics import print_figures


def test_a_run_without_actions_or_sightings_prints_no_nan_figures(capsys) -> None:
    print_figures([], [], [])
    assert capsys.readouterr().out == ""


def test_the_figures_give_median_p90_and_max_of_what_was_counted(capsys) -> None:
    print_figures([0.5, 0.1, 0.3], [], [(0.001, 0.0, 0.01)])
    lines = capsys.readouterr().out.splitlines()
    assert lines[0] == "wall per physical action: median 0.300 s, p90 0.500 s, max 0.500 s"
    assert len(lines) == 4 and "(1 sightings)" in lines[1] and "nan" not in "".join(lines)
