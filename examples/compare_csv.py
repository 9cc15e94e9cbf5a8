"""The CSV writer of the examples' comparison scripts (table.py, compare.py): one row per
condition, our value beside the paper's, an empty cell where a value is missing."""
import csv
import math


def cell(v):
    """A CSV cell: empty for a missing value."""
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return ""
    return f"{v:.6g}" if isinstance(v, float) else str(v)


def write_csv(path, header, rows):
    """Write `rows` (lists of values, in `header` order) under `header` to `path`."""
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        for r in rows:
            w.writerow([cell(v) for v in r])
