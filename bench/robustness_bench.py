"""The large meshes issue 7 says must succeed, outside ctest: the Stanford bunny (holes and 1113
unreferenced vertices) and the genus-11 CAD turbine, from /work/shared/meshes (or SRMESH_MESHES).
Each must exit 0 within the timeout with a valid mesh that keeps the cleaned input's Euler
characteristic and boundary loops (the checks of tests/python/test_robustness.py), except the
last, the bunny again with a full disk (file size limit) at its output: exit 4, stale output
kept.

usage: SRMESH_BINARY=build/bin/srmesh /usr/bin/python3 bench/robustness_bench.py [extra args]
"""
import os
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
os.environ.setdefault("SRMESH_TESTING_DATA", os.path.join(HERE, "..", "testing_data"))
os.environ.setdefault("SRMESH_BINARY", os.path.join(HERE, "..", "build", "bin", "srmesh"))
sys.path.insert(0, os.path.join(HERE, "..", "tests", "python"))
import test_robustness as rb  # noqa: E402

MESHES = os.environ.get("SRMESH_MESHES", "/work/shared/meshes")
rb.TIMEOUT = int(os.environ.get("SRMESH_BENCH_TIMEOUT", "600"))
extra = sys.argv[1:]
cases = [rb.Case("stanford_bunny.obj (5 holes, 1113 unreferenced vertices)",
                 lambda d: os.path.join(MESHES, "stanford_bunny.obj"), args=extra, expect="ok",
                 topology="input"),
         rb.Case("turbine.ply (genus 11, CAD)", lambda d: os.path.join(MESHES, "turbine.ply"),
                 args=extra, expect="ok", topology="input"),
         # The whole run, then a full disk (file size limit 64 KB) at the output: exit 4, the
         # stale output kept, no temporary (issue 17).
         rb.Case("stanford_bunny.obj, full disk at the .ply output",
                 lambda d: os.path.join(MESHES, "stanford_bunny.obj"), args=extra, expect="error",
                 code=4, output="out.ply", stale=True, fsize=65536)]
root = tempfile.mkdtemp(prefix="srmesh-robustness-bench-")
results = [rb.run_case(c, root) for c in cases]
print(rb.markdown_table(results))
for r in results:
    if r["problems"]:
        print("FAIL", r["case"].name, r["problems"], r.get("stderr", "")[-800:])
sys.exit(1 if any(r["problems"] for r in results) else 0)
