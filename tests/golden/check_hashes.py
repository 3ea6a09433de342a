#!/usr/bin/env python3
"""Golden state hashes: runs `mote run FILE --frames N --threads T --json` for every row of
tests/golden/state_hashes.tsv and compares the state hash with the table's, so that a change of
results (between builds, compilers, or by a change to the physics or emission) shows.

Every example scene (scenes/*.scene.json) and every preset of `mote new` (presets/catalog.json)
must have rows, with 1 and 2 threads (the results are the same bits whatever the count).

Usage: check_hashes.py --root REPO --mote PATH_TO_MOTE [--update]
--update rewrites the table with this build's hashes (keeping its files, frames and threads,
adding rows for new examples); a changed hash needs a reason in the commit that changes it.
"""
import argparse
import json
import pathlib
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

TABLE = pathlib.Path("tests/golden/state_hashes.tsv")
HEADER = ("# Golden state hashes (tests/golden/check_hashes.py). Regenerate: tests/golden/check_hashes.py "
          "--root . --mote build/release/apps/mote/mote --update; a changed hash needs a reason in its commit.\n"
          "# file\tframes\tthreads\tstate_hash\n")
DEFAULT_FRAMES = 90
# Frames for new rows where 90 would not be cheap (the sanitizers run this ~10x slower).
FRAMES = {"scenes/stress.scene.json": 20}  # 133,000 particles by then
THREADS = (1, 2)


def read_table(path):
    rows = []
    for number, line in enumerate(path.read_text().splitlines(), 1):
        if not line.strip() or line.startswith("#"):
            continue
        fields = line.split("\t")
        if len(fields) != 4 or not fields[1].isdigit() or not fields[2].isdigit():
            raise SystemExit(f"{path}:{number}: must be file<TAB>frames<TAB>threads<TAB>hash, got {line!r}")
        rows.append((fields[0], int(fields[1]), int(fields[2]), fields[3]))
    return rows


def examples(root):
    files = sorted(str(p.relative_to(root)) for p in (root / "scenes").glob("*.scene.json"))
    for entry in json.loads((root / "presets" / "catalog.json").read_text()):
        if entry["file"] not in files:
            files.append(entry["file"])
    return files


def state_hash(mote, root, file, frames, threads):
    command = [str(mote), "run", str(root / file), "--frames", str(frames), "--threads", str(threads), "--json",
               "--progress", "none"]
    done = subprocess.run(command, capture_output=True, text=True, timeout=900)
    if done.returncode != 0:
        return None, f"exit {done.returncode}: {done.stderr.strip()}"
    try:
        return json.loads(done.stdout)["state_hash"], ""
    except (ValueError, KeyError) as e:
        return None, f"no state hash in the output ({e}): {done.stdout[:300]}"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", type=pathlib.Path, required=True)
    parser.add_argument("--mote", type=pathlib.Path, required=True)
    parser.add_argument("--update", action="store_true", help="rewrite the table with this build's hashes")
    args = parser.parse_args()
    table = args.root / TABLE
    rows = read_table(table) if table.exists() else []
    listed = {file for file, *_ in rows}
    missing = [f for f in examples(args.root) if f not in listed]
    if args.update:
        rows += [(f, FRAMES.get(f, DEFAULT_FRAMES), t, "") for f in missing for t in THREADS]
    with ThreadPoolExecutor(max_workers=2) as pool:  # two runs at a time: at most 2 + 2 threads
        hashes = list(pool.map(lambda row: state_hash(args.mote, args.root, *row[:3]), rows))

    failures = []
    for (file, frames, threads, expected), (got, error) in zip(rows, hashes):
        where = f"{file} --frames {frames} --threads {threads}"
        if got is None:
            failures.append(f"{where}: {error}")
        elif got != expected and not args.update:
            failures.append(f"{where}: state hash {got}, the table says {expected}")
    if args.update:
        if failures:
            print("\n".join(failures))
            return 1
        table.write_text(HEADER + "".join(f"{f}\t{n}\t{t}\t{h}\n"
                                          for (f, n, t, _), (h, _) in zip(rows, hashes)))
        changed = sum(1 for row, (h, _) in zip(rows, hashes) if row[3] != h)
        print(f"{table}: {len(rows)} rows, {changed} new or changed")
        return 0
    for file in missing:
        failures.append(f"{file}: an example without a row in {TABLE} (add it with --update)")
    for file in sorted(listed):
        if not (args.root / file).exists():
            failures.append(f"{file}: in {TABLE} but not in the repository")
        threads = {t for f, _, t, _ in rows if f == file}
        if not set(THREADS) <= threads:
            failures.append(f"{file}: needs rows for threads {', '.join(map(str, THREADS))}, has {sorted(threads)}")
    for f in failures:
        print("FAIL " + f)
    print(f"{len(rows)} runs, {len(failures)} failures" if failures else f"{len(rows)} runs: every state hash as in {TABLE}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
