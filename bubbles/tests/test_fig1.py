"""The paper's Fig. 1: on an 8 x 11 grid (cells numbered 1..88 row by row from the
top) the cells 35, 36, 37, 43, 44, 45, 51, 52, 53, 28 and 20 are above the
threshold. bfbBubbles must find exactly one bubble of exactly those 11 cells,
whichever cell the search starts from: we renumber the mesh so that each of the
11 cells in turn is cell 0 (where the union-find scan starts), with the other
cells in random order, for both connectivities."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
import foamcase as fc  # noqa: E402

check = fc.Checker()
FIG1 = [35, 36, 37, 43, 44, 45, 51, 52, 53, 28, 20]
nx, ny, d = 8, 11, 0.5e-3
base = fc.hex_mesh(np.arange(nx + 1) * d, np.arange(ny + 1) * d, [0, d])


def paper_number(c):
    """hex_mesh cell index (row 0 at the bottom) -> the figure's number (row 1 at the top)."""
    i, j = c % nx, c // nx
    return (ny - 1 - j) * nx + i + 1


numbers = np.array([paper_number(c) for c in range(nx * ny)])
rng = np.random.default_rng(1)
for seed in FIG1:
    seed_cell = int(np.nonzero(numbers == seed)[0][0])
    others = [c for c in range(nx * ny) if c != seed_cell]
    rng.shuffle(others)
    order = [seed_cell] + others               # new index -> old cell
    perm = np.empty(nx * ny, int)
    perm[np.array(order)] = np.arange(nx * ny)  # old cell -> new index
    m = fc.renumber(base, perm)
    eps = np.full(nx * ny, 0.5)
    new_numbers = np.empty(nx * ny, int)
    new_numbers[perm] = numbers
    eps[np.isin(new_numbers, FIG1)] = 0.85
    case = fc.workdir("fig1_%d" % seed)
    fc.write_mesh(case, m)
    fc.write_field(case, 0, "voidfraction", eps, m)
    for conn in ([], ["-vertexConnectivity"]):
        fc.run(["-case", case, "-quiet", "-writeLabels"] + conn)
        lab = fc.read_label_field(os.path.join(case, "0", "bubbleLabel"))
        res = fc.load(case)
        found = sorted(new_numbers[lab == 0].tolist())
        check(len(res["bubbles"]["n_cells"]) == 1 and res["bubbles"]["n_cells"][0] == 11 and found == sorted(FIG1),
              "start at cell %d, %s connectivity: one bubble, cells %s" % (seed, "vertex" if conn else "face", found))
check.done()
