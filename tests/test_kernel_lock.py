"""flexsc.core.kernel_lock: two processes that enter the compile lock of the same module run their
blocks one after the other (so a second job loads numba's cached kernels instead of compiling
them again), and a module in a directory the lock cannot be created in runs unlocked."""
import subprocess
import sys
from pathlib import Path

from flexsc.core.kernel_lock import kernel_compile_lock

ROOT = Path(__file__).resolve().parents[1]
HOLD = """
import sys, time
sys.path.insert(0, {pkg!r})
from flexsc.core.kernel_lock import kernel_compile_lock
with kernel_compile_lock({module!r}):
    t0 = time.time()
    time.sleep(0.6)
    print(t0, time.time())
"""


def test_two_processes_take_turns(tmp_path):
    module = tmp_path / "kernels.py"
    module.write_text("")
    code = HOLD.format(pkg=str(ROOT / "workflow"), module=str(module))
    procs = [subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True) for _ in range(2)]
    spans = sorted(tuple(map(float, p.communicate(timeout=60)[0].split())) for p in procs)
    assert all(p.returncode == 0 for p in procs)
    (a0, a1), (b0, b1) = spans
    assert b0 >= a1 - 1e-3, spans                      # the second block starts after the first ends
    assert (tmp_path / "__pycache__" / ".numba-compile.lock").exists()


def test_no_lock_where_it_cannot_be_created(tmp_path):
    blocked = tmp_path / "pkg"
    blocked.mkdir()
    (blocked / "__pycache__").write_text("a file, not a directory")
    ran = []
    with kernel_compile_lock(blocked / "kernels.py"):
        ran.append(1)
    assert ran == [1]
