"""Execute every notebook in notebooks/ headless (nbclient, Python kernel) and fail on any
error or failed assertion. The kernel imports the build's module (PYTHONPATH).
    python3 tests/notebooks/run_notebooks.py NOTEBOOK_DIR [OUTPUT_DIR]
With OUTPUT_DIR the executed notebooks are written there (for looking at them)."""
import os
import sys
import time

import nbformat
from nbclient import NotebookClient
from nbclient.exceptions import CellExecutionError

folder = sys.argv[1]
outdir = sys.argv[2] if len(sys.argv) > 2 else None
books = sorted(f for f in os.listdir(folder) if f.endswith(".ipynb"))
if not books:
    print("no notebooks")
    sys.exit(1)
failed = 0
for name in books:
    path = os.path.join(folder, name)
    nb = nbformat.read(path, as_version=4)
    client = NotebookClient(nb, timeout=300, kernel_name="python3", resources={"metadata": {"path": folder}})
    t0 = time.time()
    try:
        client.execute()
        print(f"ok   {name} ({time.time() - t0:.1f} s)")
    except CellExecutionError as e:
        failed += 1
        print(f"FAIL {name}:\n{str(e)[:3000]}")
    if outdir:
        os.makedirs(outdir, exist_ok=True)
        nbformat.write(nb, os.path.join(outdir, name))
print(f"{len(books) - failed} passed, {failed} failed")
sys.exit(1 if failed else 0)
