"""A stand-in for `python3 -m htloops._one` (batch --runner): a mesh whose file name holds
"crash" aborts, one with "hang" never answers; any other goes to htloops._one."""
import os
import sys
import time

name = os.path.basename(sys.argv[1])
if "crash" in name:
    os.abort()
if "hang" in name:
    time.sleep(10 ** 6)
os.execv(sys.executable, [sys.executable, "-m", "htloops._one"] + sys.argv[1:])
