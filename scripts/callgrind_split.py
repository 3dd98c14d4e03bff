#!/usr/bin/env python3
"""The instructions of one fast-path run (or its floor) by part, from a callgrind profile of
kernel_bench --profile-runs (issue 9, item 4).

Usage:
  valgrind --tool=callgrind --callgrind-out-file=impact.out \\
      --toggle-collect='*profile_simulate*' ./build/kernel_bench --profile-runs 200 \\
      --profile-case Impact
  python3 scripts/callgrind_split.py impact.out 200
('*profile_floor*' profiles the floor instead.) The parts: the right-hand sides; the
Runge-Kutta stage arithmetic (stages_n without its rhs); the error norm; step() itself (step
control, copies); root location (find_root: the events at each step's end and the crossing
searches); the figure monitor; restarts (reset without its rhs); the rest (setup, the loop, the
relay, the recorder). Inclusive costs from callgrind_annotate --tree=calling, divided by N."""
import re
import subprocess
import sys


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    path, n = sys.argv[1], int(sys.argv[2])
    out = subprocess.run(['callgrind_annotate', '--tree=calling', '--inclusive=yes',
                          '--threshold=100', path], capture_output=True, text=True,
                         check=True).stdout
    incl, edges, cur = {}, {}, None
    for line in out.splitlines():
        m = re.match(r'\s*([\d,]+) \([^)]*\)\s+(\*|>)\s+\S*?:(.*?) (?:\([\d,]+x\) )?\[', line)
        if not m:
            continue
        cost, kind, name = int(m.group(1).replace(',', '')), m.group(2), m.group(3)
        if kind == '*':
            cur = name
            incl[name] = incl.get(name, 0) + cost
        elif cur:
            edges[(cur, name)] = edges.get((cur, name), 0) + cost

    def inclusive(sub):
        return sum(v for k, v in incl.items() if sub in k)

    def edge(a, b):
        return sum(v for (x, y), v in edges.items() if a in x and b in y)

    rhs_names = ['HybridSystem::rhs', 'FloorSystem::rhs']

    def rhs_under(f):
        return sum(edge(f, r) for r in rhs_names) or edge(f, 'Model::rhs(')

    total = inclusive('profile_simulate') or inclusive('profile_floor')
    if not total:
        sys.exit(f'{path}: no profile_simulate or profile_floor in the profile')
    step = 'FastIntegrator::step('
    root = edge(step, 'FastIntegrator::find_root')
    parts = {
        'rhs': sum(inclusive(r) for r in rhs_names) or inclusive('Model::rhs('),
        'RK stages (arithmetic)':
            inclusive('FastIntegrator::stages_n') - rhs_under('FastIntegrator::stages_n'),
        'error norm': inclusive('FastIntegrator::error_norm'),
        'step control, copies (step() itself)':
            inclusive(step) - edge(step, 'stages_n') - edge(step, 'error_norm') - root,
        'root location (find_root)': root,
        'figure monitor': inclusive('FigureMonitor::step(') + inclusive('FigureMonitor::start('),
        'restart (reset, without its rhs)':
            inclusive('FastIntegrator::reset(') - rhs_under('FastIntegrator::reset(') -
            rhs_under('initial_step_size'),
    }
    parts['rest (setup, loop, relay, recorder)'] = total - sum(parts.values())
    print(f'{path}: {total / n:,.0f} instructions per run')
    for k, v in parts.items():
        print(f'  {k:40s} {v / n:12,.0f}  {100 * v / total:5.1f} %')


if __name__ == '__main__':
    main()
