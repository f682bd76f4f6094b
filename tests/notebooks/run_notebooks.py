"""Execute every notebook in notebooks/ headless (nbclient, Python kernel) and fail on any
error or failed assertion, or on a drawing cell whose figure is lost in the notebook's HTML
export (what `jupyter nbconvert --to html --execute` writes: each such cell must show an
<img>). The kernel imports the build's module (PYTHONPATH).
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
    def shown(cell):
        return any("image/png" in o.get("data", {}) or "<img" in str(o.get("data", {}).get("text/html", ""))
                   for o in cell.get("outputs", []))

    return [k for k in drawing_cells(nb) if not shown(nb.cells[k])]


def html_figures_missing(nb, cells):
    """Of the drawing cells `cells`, those without an <img> in the notebook's HTML export
    (nbconvert's HTMLExporter, the lab template: one 'jp-Cell ' block per cell, in order)."""
    from nbconvert import HTMLExporter

    html, _ = HTMLExporter().from_notebook_node(nb)
    blocks = html.split('class="jp-Cell ')[1:]
    if len(blocks) != len(nb.cells):
        return cells  # the template changed: treat it as a failure to look at
    return [k for k in cells if "<img" not in blocks[k]]


def drawing_cells(nb):
    """The code cells that draw: matplotlib, or an sdomain.plot(...) as the cell's value."""
    cells = []
    for k, cell in enumerate(nb.cells):
        if cell.cell_type != "code":
            continue
        last = [l for l in cell.source.strip().splitlines() if l.strip()][-1:] or [""]
        if "plt." in cell.source or ("sdomain.plot(" in last[0] and "=" not in last[0].split("(")[0]):
            cells.append(k)
    return cells


failed = 0
for name in books:
    path = os.path.join(folder, name)
    nb = nbformat.read(path, as_version=4)
    client = NotebookClient(nb, timeout=300, kernel_name="python3", resources={"metadata": {"path": folder}})
    t0 = time.time()
    try:
        client.execute()
        missing = figures_missing(nb)
        lost = html_figures_missing(nb, drawing_cells(nb))
        if missing:
            failed += 1
            print(f"FAIL {name}: no figure shown by cell {missing} (teaching review defects 23, 24)")
        elif lost:
            failed += 1
            print(f"FAIL {name}: the HTML export shows no <img> for cell {lost} (issue 18 item 7)")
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
