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


def figures_missing(nb):
    """The code cells that draw (matplotlib, or sdomain.plot as the cell's value) but show no
    image an exported notebook keeps: PNG, or HTML with an <img> (SVG markup alone is
    stripped by nbconvert's HTML sanitiser)."""
    missing = []
    for k, cell in enumerate(nb.cells):
        if cell.cell_type != "code":
            continue
        src = cell.source
        last = [l for l in src.strip().splitlines() if l.strip()][-1:] or [""]
        draws = "plt." in src or ("sdomain.plot(" in last[0] and "=" not in last[0].split("(")[0])
        if not draws:
            continue
        shown = any("image/png" in o.get("data", {}) or "<img" in str(o.get("data", {}).get("text/html", ""))
                    for o in cell.get("outputs", []))
        if not shown:
            missing.append(k)
    return missing


failed = 0
for name in books:
    path = os.path.join(folder, name)
    nb = nbformat.read(path, as_version=4)
    client = NotebookClient(nb, timeout=300, kernel_name="python3", resources={"metadata": {"path": folder}})
    t0 = time.time()
    try:
        client.execute()
        missing = figures_missing(nb)
        if missing:
            failed += 1
            print(f"FAIL {name}: no figure shown by cell {missing} (teaching review defects 23, 24)")
        else:
            print(f"ok   {name} ({time.time() - t0:.1f} s)")
    except CellExecutionError as e:
        failed += 1
        print(f"FAIL {name}:\n{str(e)[:3000]}")
    if outdir:
        os.makedirs(outdir, exist_ok=True)
        nbformat.write(nb, os.path.join(outdir, name))
print(f"{len(books) - failed} passed, {failed} failed")
sys.exit(1 if failed else 0)
