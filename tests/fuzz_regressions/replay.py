"""Replays every input kept under tests/fuzz_regressions/<format>/ through `srmesh stats`:
each must end with exit code 3 (bad input) and exactly one stderr line "srmesh: error: ...",
within 60 s. These are the crashers, hangs and wrong answers found by fuzzing and by the hostile
tester of issue 17 (bench/fuzz.sh, docs/robustness.md). Usage: replay.py SRMESH DIR."""
import os
import subprocess
import sys


def main():
    binary, root = sys.argv[1], sys.argv[2]
    failures, count = [], 0
    for fmt in sorted(os.listdir(root)):
        folder = os.path.join(root, fmt)
        if not os.path.isdir(folder):
            continue
        for name in sorted(os.listdir(folder)):
            path = os.path.join(folder, name)
            count += 1
            try:
                run = subprocess.run([binary, "stats", path], capture_output=True, timeout=60)
            except subprocess.TimeoutExpired:
                failures.append(f"{fmt}/{name}: no answer within 60 s")
                continue
            lines = run.stderr.decode("utf-8", "replace").splitlines()
            if run.returncode != 3 or len(lines) != 1 or not lines[0].startswith("srmesh: error: "):
                failures.append(f"{fmt}/{name}: exit {run.returncode}, stderr {lines!r}")
    for f in failures:
        print("FAIL", f)
    print(f"{count - len(failures)} of {count} inputs rejected cleanly (exit 3, one error line)")
    return 1 if failures or count == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
