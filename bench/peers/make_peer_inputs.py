#!/usr/bin/env python3
"""Turn a demcal packing file ('# box xlo xhi ylo yhi zlo zhi' then 'x y z r' lines, SI units)
into the inputs LAMMPS and LIGGGHTS read for the side-by-side benchmark:
  OUTDIR/TAG.data       read_data file (atom_style sphere / granular: id type diameter density x y z)
  OUTDIR/TAG_box.inc    the six wall faces as LAMMPS/LIGGGHTS equal-style variables
  OUTDIR/TAG_top.stl    the moving top wall as a two-triangle mesh (LIGGGHTS fix mesh/surface)
usage: make_peer_inputs.py PACKING TAG OUTDIR"""
import os
import sys

DENSITY = 2150.0  # kg/m3, as dem_bench's SceneParams
PAD = 0.005       # m of simulation domain outside the walls (atoms never reach it)


def read_packing(path):
    box, balls = None, []
    with open(path) as f:
        for line in f:
            if line.startswith('# box'):
                box = [float(v) for v in line.split()[2:8]]
            elif line.strip() and not line.startswith('#'):
                balls.append(tuple(float(v) for v in line.split()[:4]))
    if box is None or not balls:
        sys.exit('%s: needs a "# box" line and ball lines' % path)
    return box, balls


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    path, tag, outdir = sys.argv[1:]
    os.makedirs(outdir, exist_ok=True)
    box, balls = read_packing(path)
    lo, hi = box[0::2], box[1::2]
    with open(os.path.join(outdir, tag + '.data'), 'w') as f:
        f.write('demcal packing %s\n\n%d atoms\n2 atom types\n\n' % (os.path.basename(path), len(balls)))
        for a, name in enumerate('xyz'):
            f.write('%.9e %.9e %slo %shi\n' % (lo[a] - PAD, hi[a] + PAD, name, name))
        f.write('\nAtoms\n\n')
        for k, (x, y, z, r) in enumerate(balls, 1):
            f.write('%d 1 %.9e %.1f %.9e %.9e %.9e\n' % (k, 2.0 * r, DENSITY, x, y, z))
    names = ['xlo', 'xhi', 'ylo', 'yhi', 'zlo', 'zhi']
    with open(os.path.join(outdir, tag + '_box.inc'), 'w') as f:
        for name, v in zip(names, box):
            f.write('variable w%s equal %.9e\n' % (name, v))
        f.write('variable topArea equal %.9e\n' % ((hi[0] - lo[0]) * (hi[1] - lo[1])))
    # Top wall: a square a little wider than the box (still inside the domain), normal -z.
    x0, x1, y0, y1, z = lo[0] - 0.002, hi[0] + 0.002, lo[1] - 0.002, hi[1] + 0.002, hi[2]
    with open(os.path.join(outdir, tag + '_top.stl'), 'w') as f:
        f.write('solid top\n')
        for tri in (((x0, y0, z), (x1, y1, z), (x1, y0, z)), ((x0, y0, z), (x0, y1, z), (x1, y1, z))):
            f.write(' facet normal 0 0 -1\n  outer loop\n')
            for p in tri:
                f.write('   vertex %.9e %.9e %.9e\n' % p)
            f.write('  endloop\n endfacet\n')
        f.write('endsolid top\n')
    print('%s: %d balls, box %s -> %s' % (tag, len(balls), box, outdir))


if __name__ == '__main__':
    main()
