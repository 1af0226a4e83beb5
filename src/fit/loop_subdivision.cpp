// OpenSubdiv Far helpers: Loop topology refiners, refinement of position primvars, and
// loop_refine.
#include "fit/subdivision_fit_internal.h"

#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

namespace srmesh
{
namespace fit_internal
{

Refiner make_refiner(const std::vector<int>& verts_per_face, const std::vector<int>& face_verts,
  int num_vertices, const std::vector<int>& sharp_corners, Sdc::Options::VtxBoundaryInterpolation
  boundary, int levels)
{
  Far::TopologyDescriptor desc;
  desc.numVertices = num_vertices;
  desc.numFaces = static_cast<int>(verts_per_face.size());
  desc.numVertsPerFace = verts_per_face.data();
  desc.vertIndicesPerFace = face_verts.data();
  std::vector<float> weights(sharp_corners.size(), Sdc::Crease::SHARPNESS_INFINITE);
  desc.numCorners = static_cast<int>(sharp_corners.size());
  desc.cornerVertexIndices = sharp_corners.empty() ? nullptr : sharp_corners.data();
  desc.cornerWeights = sharp_corners.empty() ? nullptr : weights.data();
  Sdc::Options sdc;
  sdc.SetVtxBoundaryInterpolation(boundary);
  Far::TopologyRefinerFactory<Far::TopologyDescriptor>::Options opts(Sdc::SCHEME_LOOP, sdc);
  Refiner refiner(Far::TopologyRefinerFactory<Far::TopologyDescriptor>::Create(desc, opts));
  if (!refiner)
  {
    throw ProcessingError("OpenSubdiv could not build the topology refiner");
  }
  Far::TopologyRefiner::UniformOptions uniform(levels);
  uniform.fullTopologyInLastLevel = true;
  refiner->RefineUniform(uniform);
  return refiner;
}

std::vector<Point3> refine_positions(const Far::TopologyRefiner& refiner,
  const std::vector<Point3>& coarse)
{
  Far::PrimvarRefinerReal<double> primvar(refiner);
  std::vector<Point3> cur = coarse;
  for (int l = 1; l <= refiner.GetMaxLevel(); ++l)
  {
    std::vector<Point3> next(refiner.GetLevel(l).GetNumVertices());
    Point3* dst = next.data();
    primvar.Interpolate(l, cur.data(), dst);
    cur.swap(next);
  }
  return cur;
}

Point3 to_point(const Vec3& v)
{
  Point3 p;
  p.p[0] = v.x();
  p.p[1] = v.y();
  p.p[2] = v.z();
  return p;
}

} // namespace fit_internal

TriMesh loop_refine(const TriMesh& mesh, int levels)
{
  using namespace fit_internal;
  if (levels < 0 || levels > 6)
  {
    throw InvalidParameter("loop_refine: levels must be in [0, 6]");
  }
  std::vector<int> vpf(mesh.faces.size(), 3), fv;
  for (const Face& f : mesh.faces)
  {
    fv.insert(fv.end(), f.begin(), f.end());
  }
  Refiner refiner =
    make_refiner(vpf, fv, mesh.num_vertices(), {}, Sdc::Options::VTX_BOUNDARY_EDGE_ONLY, levels);
  std::vector<Point3> coarse;
  for (const Vec3& p : mesh.points)
  {
    coarse.push_back(to_point(p));
  }
  const std::vector<Point3> refined = refine_positions(*refiner, coarse);
  TriMesh out;
  for (const Point3& p : refined)
  {
    out.points.push_back(to_vec(p));
  }
  const Far::TopologyLevel& last = refiner->GetLevel(levels);
  for (int f = 0; f < last.GetNumFaces(); ++f)
  {
    const auto t = last.GetFaceVertices(f);
    out.faces.push_back({ t[0], t[1], t[2] });
  }
  return out;
}

} // namespace srmesh
