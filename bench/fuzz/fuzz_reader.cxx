// libFuzzer harness for one mesh reader of the srmesh command line (SRMESH_FUZZ_EXT: "ply",
// "obj", "stl", "off", "vtk" or "vtp"). PLY, OBJ, STL and legacy VTK bytes go to
// srmesh::cli::parse_mesh, srmesh's own parser of that format and then read_mesh's checks and
// triangulation, in memory; OFF and VTP bytes are written to a file with that extension and read
// with srmesh::cli::read_mesh, exactly what `srmesh stats FILE` does first. Any input must end in
// a mesh or in a cli::Failure of exit code 3 (bad input); anything else (a crash, a sanitizer
// report, another exception, a hang) is a finding. With SRMESH_FUZZ_REMESH defined, a mesh that
// was read is also remeshed at a small target (srmesh::remesh()), its failures being
// srmesh::Error. Built and run by bench/fuzz.sh.
#include "cli.h"
#include "vtkSRMeshConvertInternal.h"
#ifdef SRMESH_FUZZ_REMESH
#include "remesh/remesh.h"
#endif

#include <vtkPolyData.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>

namespace
{
std::string file_name()
{
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir ? dir : "/tmp") + "/srmesh-fuzz-" + std::to_string(::getpid()) + "." +
    SRMESH_FUZZ_EXT;
}
} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  srmesh::cli::quiet_vtk_output();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static const std::string ext = SRMESH_FUZZ_EXT;
  static const bool in_memory = ext == "ply" || ext == "obj" || ext == "stl" || ext == "vtk";
  static const std::string path = file_name();
  if (!in_memory)
  {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f)
    {
      std::abort();
    }
    if (size > 0 && std::fwrite(data, 1, size, f) != size)
    {
      std::abort();
    }
    std::fclose(f);
  }
  try
  {
    vtkSmartPointer<vtkPolyData> mesh = in_memory
      ? srmesh::cli::parse_mesh(reinterpret_cast<const char*>(data), size, ext, path)
      : srmesh::cli::read_mesh(path);
#ifdef SRMESH_FUZZ_REMESH
    srmesh::TriMesh tri = srmesh::bridge::to_trimesh(mesh, false);
    if (tri.num_faces() <= 2000)
    {
      srmesh::RemeshOptions options;
      options.target_vertices = 40;
      try
      {
        srmesh::remesh(tri, options);
      }
      catch (const srmesh::Error&)
      {
      }
    }
#endif
  }
  catch (const srmesh::cli::Failure& e)
  {
    if (e.code != srmesh::cli::kInput)
    {
      std::fprintf(stderr, "unexpected exit code %d: %s\n", int(e.code), e.what());
      std::abort();
    }
  }
  return 0;
}
