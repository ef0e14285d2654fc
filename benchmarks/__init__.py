"""Long-running acceptance benchmarks (run as scripts; the tests import reduced versions)."""
