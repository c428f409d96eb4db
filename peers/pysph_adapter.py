# SPDX-License-Identifier: GPL-3.0-or-later
"""PySPH's output as a foreign run folder (docs/foreign.md): the only PySPH-specific code.

usage: pysph_adapter.py PYSPH_OUTPUT_DIR RUN_DIR [--threads N] [--code TEXT]

Reads every output file of a PySPH run with PySPH's own reader (pysph.solver.utils:
get_files, iter_output) and writes, per file, RUN_DIR/snap_<step>.vtk: legacy VTK with
the positions, the field 'type' (0: the drop, the fluid of colour 1; 2: the fluid around
it, colour 0; 1: the wall), PySPH's own pressure 'p' as 'pressure' and the velocity; then
RUN_DIR/run.json: status (ok when PySPH's .info says the run completed), t (its last output),
wall_s (the .info's time of the run itself, set-up and compilation excluded), steps, threads
and the code's name. The judge derives everything else from these (build/vv peer).
"""
import glob
import json
import os
import sys

import numpy as np
import pysph
from pysph.solver.utils import get_files, iter_output

# the snapshot types of the foreign format (verify/vv.h: VV_PEER_*)
FLUID, WALL, OTHER = 0, 1, 2


def write_vtk(path, t, step, x, y, typ, p, u, v):
    n = len(x)
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write("# vtk DataFile Version 3.0\n")
        f.write("PySPH output t=%.10g step=%d\nASCII\nDATASET POLYDATA\n" % (t, step))
        f.write("POINTS %d double\n" % n)
        np.savetxt(f, np.column_stack([x, y, np.zeros(n)]), fmt="%.12g")
        f.write("VERTICES %d %d\n" % (n, 2 * n))
        np.savetxt(f, np.column_stack([np.ones(n, dtype=int), np.arange(n)]), fmt="%d")
        f.write("POINT_DATA %d\nSCALARS type int 1\nLOOKUP_TABLE default\n" % n)
        np.savetxt(f, typ, fmt="%d")
        f.write("SCALARS pressure double 1\nLOOKUP_TABLE default\n")
        np.savetxt(f, p, fmt="%.10g")
        f.write("VECTORS velocity double\n")
        np.savetxt(f, np.column_stack([u, v, np.zeros(n)]), fmt="%.10g")
    os.replace(tmp, path)


def main(argv):
    args, threads, code = [], None, "PySPH " + pysph.__version__
    i = 1
    while i < len(argv):
        if argv[i] == "--threads" and i + 1 < len(argv):
            threads = int(argv[i + 1])
            i += 2
        elif argv[i] == "--code" and i + 1 < len(argv):
            code = argv[i + 1]
            i += 2
        else:
            args.append(argv[i])
            i += 1
    if len(args) != 2:
        sys.stderr.write(__doc__)
        return 2
    src, dst = args
    files = get_files(src)
    if not files:
        sys.stderr.write("pysph_adapter: %s: no PySPH output files\n" % src)
        return 2
    os.makedirs(dst, exist_ok=True)
    for old in glob.glob(os.path.join(dst, "snap_*.vtk")):
        os.remove(old)
    t = step = None
    for sd, fluid, wall in iter_output(files, "fluid", "wall"):
        t, step = sd["t"], int(sd["count"])
        typ = np.concatenate([np.where(fluid.color == 1, FLUID, OTHER), np.full(len(wall.x), WALL)])
        cat = lambda a, b: np.concatenate([a, b])
        write_vtk(os.path.join(dst, "snap_%06d.vtk" % step), t, step, cat(fluid.x, wall.x), cat(fluid.y, wall.y),
                  typ, cat(fluid.p, wall.p), cat(fluid.u, wall.u), cat(fluid.v, wall.v))
    info = {}
    infos = glob.glob(os.path.join(src, "*.info"))
    if infos:
        with open(infos[0]) as f:
            info = json.load(f)
    run = {"code": code, "status": "ok" if info.get("completed") else "failed",
           "message": "" if info.get("completed") else "PySPH's .info does not say completed",
           "wall_s": info.get("cpu_time"), "steps": step, "t": t, "output_files": len(files)}
    if threads is not None:
        run["threads"] = threads
    with open(os.path.join(dst, "run.json"), "w") as f:
        json.dump(run, f, indent=2)
        f.write("\n")
    print("pysph_adapter: %d outputs of %s into %s (t = %g, %d steps)" % (len(files), src, dst, t, step))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
