"""Wall-clock timing shared by the comparison scripts."""
import os
import shutil
import subprocess
import time


def wall(cmd, n=5, out=None):
    """Best wall-clock time of `cmd` over n runs. `out` (a file or folder the
    command writes) is removed before each run, outside the timing, so every
    run writes fresh files: replacing existing files on ext4 also pays for the
    flush that rename-over and truncate trigger (auto_da_alloc)."""
    best = float("inf")
    for _ in range(n):
        if out is not None:
            if os.path.isdir(out):
                shutil.rmtree(out)
            elif os.path.exists(out):
                os.remove(out)
        t0 = time.perf_counter()
        subprocess.run(cmd, check=True, capture_output=True)
        best = min(best, time.perf_counter() - t0)
    return best
