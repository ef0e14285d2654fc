"""Long-running acceptance benchmarks (run as scripts; the tests import reduced versions).

Importing the package imports :mod:`deictic` first, before any benchmark imports numpy,
so that one OpenBLAS thread per process is set here too (``OPENBLAS_NUM_THREADS``,
unless the user set it).
"""

import deictic  # noqa: F401  (sets OPENBLAS_NUM_THREADS before numpy is imported)
