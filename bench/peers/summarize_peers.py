#!/usr/bin/env python3
"""Summarise run_peers.sh output: per engine, size and core count the median timed wall seconds,
ball-steps per second, demcal's ratio to each peer, and the stress check (mean top-wall stress
over the timed phase, sampled every 1,000 steps, against LAMMPS within --tol).
usage: summarize_peers.py OUTDIR [--tol 0.03]"""
import glob
import os
import re
import statistics
import sys

LOOP = re.compile(r'Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms')


def parse_peer(path):
    text = open(path).read()
    if 'TIMED_RUN_BEGIN' not in text:
        return None
    timed = text.split('TIMED_RUN_BEGIN', 1)[1].split('TIMED_RUN_END', 1)[0]
    m = LOOP.search(timed)
    if not m:
        return None
    rows = []
    for line in timed.splitlines():
        f = line.split()
        if len(f) >= 4 and f[0].isdigit() and f[1].isdigit():
            rows.append([float(v) for v in f])
    stress = [r[-1] for r in rows[1:]]  # the first row is the start of the run
    after = text.split('TIMED_RUN_END', 1)[1]
    z = ke = None
    for line in after.splitlines():
        f = line.split()
        if len(f) == 5 and f[0].isdigit() and f[1].isdigit():
            ke, z = float(f[2]), float(f[3])
    cpu = re.search(r'([0-9.]+)% CPU use', timed)
    return dict(wall=float(m.group(1)), n=int(m.group(4)), steps=int(m.group(3)),
                stress=statistics.mean(stress) if stress else float('nan'), z=z, ke=ke,
                cpu=float(cpu.group(1)) / 100 if cpu else None)


def parse_demcal(path):
    for line in open(path):
        if line.startswith('RUN '):
            kv = dict(t.split('=', 1) for t in line.split()[1:])
            return dict(wall=float(kv['wall_s']), n=int(kv['N']), steps=int(kv['steps']),
                        stress=float(kv['top_stress_mean_Pa']), z=float(kv['Z_end']),
                        ke=float(kv['KE_J']), cpu=float(kv['cpu_s']) / float(kv['wall_s']) / int(kv['threads']))
    return None


def main():
    out = sys.argv[1]
    tol = float(sys.argv[sys.argv.index('--tol') + 1]) if '--tol' in sys.argv else 0.03
    runs = {}
    for path in sorted(glob.glob(os.path.join(out, 'runs', '*.out'))):
        m = re.match(r'(\w+)_(\w+)_np(\d+)_r(\d+)\.out', os.path.basename(path))
        if not m:
            continue
        eng, tag, np_, rep = m.group(1), m.group(2), int(m.group(3)), int(m.group(4))
        r = parse_demcal(path) if eng == 'demcal' else parse_peer(path)
        if r is None:
            print('unparsed (failed run?): %s' % path, file=sys.stderr)
            continue
        runs.setdefault((tag, np_, eng), []).append(r)
    print('| N | cores | engine | runs | wall s median (min-max) | ball-steps/s median | '
          'demcal / engine | CPU use | mean top-wall stress kPa | vs LAMMPS | Z end | KE end J |')
    print('|---|---|---|---|---|---|---|---|---|---|---|---|')
    ok = True
    keys = sorted(runs, key=lambda k: (runs[k][0]['n'], k[1], ['demcal', 'lammps', 'liggghts'].index(k[2])))
    for key in keys:
        tag, np_, eng = key
        rs = runs[key]
        walls = [r['wall'] for r in rs]
        wmed = statistics.median(walls)
        bsps = statistics.median([r['n'] * r['steps'] / r['wall'] for r in rs])
        dem = runs.get((tag, np_, 'demcal'))
        ratio = '-'
        if dem and eng != 'demcal':
            ratio = '%.2f' % (statistics.median([r['wall'] for r in rs]) / statistics.median([r['wall'] for r in dem]))
        stress = statistics.median([r['stress'] for r in rs])
        ref = runs.get((tag, np_, 'lammps'))
        dev = '-'
        if ref and eng != 'lammps':
            s_ref = statistics.median([r['stress'] for r in ref])
            d = (stress - s_ref) / s_ref
            dev = '%+.2f %%' % (100 * d)
            if abs(d) > tol:
                ok = False
                dev += ' FAIL'
        cpu = [r['cpu'] for r in rs if r['cpu'] is not None]
        print('| %d | %d | %s | %d | %.2f (%.2f-%.2f) | %.3g | %s | %s | %.1f | %s | %s | %s |' % (
            rs[0]['n'], np_, eng, len(rs), wmed, min(walls), max(walls), bsps, ratio,
            '%.0f %%' % (100 * statistics.median(cpu)) if cpu else '-', stress / 1e3, dev,
            '%.2f' % rs[-1]['z'] if rs[-1]['z'] is not None else '-',
            '%.4g' % rs[-1]['ke'] if rs[-1]['ke'] is not None else '-'))
    for tag in sorted({k[0] for k in runs}, key=lambda t: runs[(t,) + next(k[1:] for k in runs if k[0] == t)][0]['n']):
        for np_ in sorted({k[1] for k in runs}):
            d1, d2 = runs.get((tag, 1, 'demcal')), runs.get((tag, 2, 'demcal'))
            if np_ == 2 and d1 and d2:
                s = statistics.median([r['wall'] for r in d1]) / statistics.median([r['wall'] for r in d2])
                print('\ndemcal %s: 2-thread speed-up %.2f, efficiency %.0f %%' % (tag, s, 50 * s))
    print('\nstress check (within %.0f %% of LAMMPS): %s' % (100 * tol, 'PASS' if ok else 'FAIL'))
    print('demcal / engine > 1 means demcal is faster (ratio of median wall times). CPU use: LAMMPS '
          'reports it; for demcal it is process CPU time / (wall x threads); below 100 % the host '
          'was busy with other work.')
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main())
