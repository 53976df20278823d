#!/usr/bin/env python3
"""Interleaved timing of issue #4's two comparisons, robust to a shared machine's drift.

    bench/convert/interleaved.py GOLDBRIDGE MDLDEC [MODEL.mdl or ""] [ROUNDS]

Each round runs, in turn: `goldbridge convert` to a new .glb, `goldbridge convert` over the
previous round's .glb, `assimp info`, `goldbridge decompile` into an emptied folder and
`mdldec` into an emptied folder; the medians over ROUNDS (default 30) are compared. Load that
changes during the run hits every command alike, which back-to-back hyperfine runs (run.sh)
cannot promise. CPU time is the children's user + system time (getrusage).
MODEL defaults to the corpus's soldier.mdl; MDLDEC_ACT_PATH defaults to mdldec's folder.
"""
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

here = os.path.dirname(os.path.abspath(__file__))
if len(sys.argv) < 3:
    sys.exit(__doc__)
goldbridge, mdldec = (os.path.abspath(p) for p in sys.argv[1:3])
model = os.path.abspath(sys.argv[3] if len(sys.argv) > 3 and sys.argv[3] else os.path.join(
    here, "../../../shared/corpus/mdl/ns/player/soldier/soldier.mdl"))
rounds = int(sys.argv[4]) if len(sys.argv) > 4 else 30
env = dict(os.environ)
env.setdefault("MDLDEC_ACT_PATH", os.path.dirname(mdldec) + "/")
work = tempfile.mkdtemp(prefix="goldbridge-interleaved-")


def emptied(folder, create):
    def prepare():
        shutil.rmtree(folder, ignore_errors=True)
        if create:
            os.makedirs(folder)
    return prepare


def timed(command, prepare):
    if prepare:
        prepare()
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env,
                   check=True)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime
    return wall * 1000, cpu * 1000


new_dir = os.path.join(work, "new")
commands = {
    "convert (new file)": ([goldbridge, "convert", model, os.path.join(new_dir, "m.glb")],
                           emptied(new_dir, True)),
    "convert (over the last)": ([goldbridge, "convert", model, os.path.join(work, "m.glb")],
                                None),
    "assimp info": (["assimp", "info", model], None),
    "decompile": ([goldbridge, "decompile", model, os.path.join(work, "ours")],
                  emptied(os.path.join(work, "ours"), False)),
    "mdldec": ([mdldec, model, os.path.join(work, "theirs")],
               emptied(os.path.join(work, "theirs"), True)),
}
times = {name: [] for name in commands}
for command, prepare in commands.values():  # warm-up
    timed(command, prepare)
for _ in range(rounds):
    for name, (command, prepare) in commands.items():
        times[name].append(timed(command, prepare))
shutil.rmtree(work, ignore_errors=True)

median = {name: (statistics.median(w for w, _ in t), statistics.median(c for _, c in t))
          for name, t in times.items()}
print(f"{rounds} rounds, load {os.getloadavg()[0]:.2f}, model {model}")
for name, (wall, cpu) in median.items():
    print(f"{name:24s} median {wall:6.1f} ms wall {cpu:6.1f} ms cpu")
for name in ("convert (new file)", "convert (over the last)"):
    print(f"{name} / assimp info: {median[name][0] / median['assimp info'][0]:.2f} wall, "
          f"{median[name][1] / median['assimp info'][1]:.2f} cpu  (goal <= 1.0)")
print(f"decompile / mdldec: {median['decompile'][0] / median['mdldec'][0]:.2f} wall, "
      f"{median['decompile'][1] / median['mdldec'][1]:.2f} cpu  (goal <= 0.5)")
