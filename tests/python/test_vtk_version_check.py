"""import srmesh next to another VTK's vtkmodules raises ImportError instead of crashing (issue 17).

A stand-in vtkmodules package that reports VTK 9.2.0 is put first on the path; the import must
fail with a message naming both versions, before the compiled module is loaded.
"""
import os
import subprocess
import sys
import tempfile

with tempfile.TemporaryDirectory() as tmp:
    pkg = os.path.join(tmp, "vtkmodules")
    os.makedirs(pkg)
    open(os.path.join(pkg, "__init__.py"), "w").close()
    with open(os.path.join(pkg, "vtkCommonCore.py"), "w") as f:
        f.write("class vtkVersion:\n"
                "    @staticmethod\n"
                "    def GetVTKVersion():\n"
                "        return '9.2.0'\n")
    env = dict(os.environ)
    env["PYTHONPATH"] = tmp + os.pathsep + env.get("PYTHONPATH", "")
    run = subprocess.run([sys.executable, "-c", "import srmesh"], env=env, capture_output=True,
                         text=True)
    assert run.returncode == 1, (run.returncode, run.stderr)
    assert "ImportError: srmesh was built against VTK 9.1" in run.stderr, run.stderr
    assert "is VTK 9.2.0" in run.stderr, run.stderr

# With the real VTK on the path it imports.
import srmesh  # noqa: E402

assert hasattr(srmesh, "vtkSRRemesher")
print("ok")
