"""The studies' one Python package: reading result files (load_result, on the generated loader
studies/shaker_output.py), the statistics (stats), the figure preamble (figures), ensembles over
seeds (ensemble) and the paper study's helpers (paper). Scripts import it with studies/ on
PYTHONPATH, which the workflow (studies/Snakefile) and the tests set."""
import shaker_output

from shaker_io.stats import fail

__all__ = ["load_result", "fail", "shaker_output"]


def load_result(path):
    """The result file at `path`, checked against the output schema (shaker_output.load); a
    missing file or one of another schema ends the script with exit 2 and a message naming it."""
    import os
    if not os.path.exists(path):
        fail(f"missing result {path}")
    try:
        return shaker_output.load(path)
    except (OSError, ValueError) as e:  # not HDF5, a file of an older shaker, or another geometry
        fail(f"{path}: {e}")
