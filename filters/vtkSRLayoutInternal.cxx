#include "vtkSRLayoutInternal.h"

#include "vtkSRMeshConvertInternal.h"

#include <cmath>
#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <string>

namespace srmesh
{
namespace bridge
{
namespace
{
vtkDataArray* need(vtkFieldData* fd, const char* name, vtkIdType tuples)
{
  vtkDataArray* a = fd ? fd->GetArray(name) : nullptr;
  if (!a)
  {
    throw InvalidInput(std::string("missing array ") + name);
  }
  if (tuples >= 0 && a->GetNumberOfTuples() != tuples)
  {
    throw InvalidInput(std::string("array ") + name + " has the wrong size");
  }
  return a;
}

int iv(vtkDataArray* a, vtkIdType i)
{
  return static_cast<int>(a->GetTuple1(i));
}

// Cells of the polydata in VTK's cell-id order (verts, lines, polys, strips), lines and polys.
struct CellList
{
  std::vector<std::vector<vtkIdType>> lines, polys;
};

CellList cells_of(vtkPolyData* data)
{
  CellList out;
  auto read = [](vtkCellArray* ca, std::vector<std::vector<vtkIdType>>& dst) {
    if (!ca)
    {
      return;
    }
    auto it = ::vtk::TakeSmartPointer(ca->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType n;
      const vtkIdType* ids;
      it->GetCurrentCell(n, ids);
      dst.emplace_back(ids, ids + n);
    }
  };
  if (data->GetNumberOfVerts() > 0 || data->GetNumberOfStrips() > 0)
  {
    throw InvalidInput("unexpected vertex or strip cells");
  }
  read(data->GetLines(), out.lines);
  read(data->GetPolys(), out.polys);
  return out;
}
} // namespace

vtkSmartPointer<vtkPolyData> layout_to_polydata(const PatchLayout& layout)
{
  const int np = static_cast<int>(layout.patches.size());
  const int nc = static_cast<int>(layout.corners.size());
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  std::vector<int> center, site, corner, kind, mface, arc_id, arc_index;
  auto add_point = [&](const Vec3& p, int c, int st, int co, int k, int mf, int a, int ai) {
    points->InsertNextPoint(p.data());
    center.push_back(c);
    site.push_back(st);
    corner.push_back(co);
    kind.push_back(k);
    mface.push_back(mf);
    arc_id.push_back(a);
    arc_index.push_back(ai);
  };
  for (int s = 0; s < np; ++s)
  {
    add_point(layout.patches[s].center, s, layout.patches[s].site_vertex, -1, -1, -1, -1, -1);
  }
  for (int c = 0; c < nc; ++c)
  {
    const PatchCorner& k = layout.corners[c];
    add_point(k.position, -1, -1, c, static_cast<int>(k.kind), k.mesh_face, -1, -1);
  }
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  std::vector<int> c_seg, c_side, c_arc, c_rev, c_left, c_right;
  for (size_t a = 0; a < layout.arcs.size(); ++a)
  {
    const PatchArc& arc = layout.arcs[a];
    std::vector<vtkIdType> ids;
    for (size_t i = 0; i < arc.polyline.size(); ++i)
    {
      ids.push_back(points->GetNumberOfPoints());
      add_point(arc.polyline[i], -1, -1, -1, -1, -1, static_cast<int>(a), static_cast<int>(i));
    }
    lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    c_seg.push_back(-1);
    c_side.push_back(-1);
    c_arc.push_back(static_cast<int>(a));
    c_rev.push_back(0);
    c_left.push_back(arc.left);
    c_right.push_back(arc.right);
  }
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  std::vector<int> original;
  for (int s = 0; s < np; ++s)
  {
    const Patch& p = layout.patches[s];
    original.push_back(p.original_corners);
    for (size_t i = 0; i < p.sides.size(); ++i)
    {
      const PatchSide& side = p.sides[i];
      const vtkIdType ids[3] = { layout.center_vertex(s), layout.corner_vertex(side.corner0),
        layout.corner_vertex(side.corner1) };
      polys->InsertNextCell(3, ids);
      c_seg.push_back(s);
      c_side.push_back(static_cast<int>(i));
      c_arc.push_back(side.arc);
      c_rev.push_back(side.reversed ? 1 : 0);
      c_left.push_back(layout.arcs[side.arc].left);
      c_right.push_back(layout.arcs[side.arc].right);
    }
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(points);
  out->SetLines(lines);
  out->SetPolys(polys);
  vtkPointData* pd = out->GetPointData();
  pd->AddArray(make_int_array("PatchCenter", center));
  pd->AddArray(make_int_array("SiteVertexId", site));
  pd->AddArray(make_int_array("CornerId", corner));
  pd->AddArray(make_int_array("CornerKind", kind));
  pd->AddArray(make_int_array("CornerMeshFace", mface));
  pd->AddArray(make_int_array("ArcId", arc_id));
  pd->AddArray(make_int_array("ArcPointIndex", arc_index));
  vtkCellData* cd = out->GetCellData();
  cd->AddArray(make_int_array("SegmentId", c_seg));
  cd->AddArray(make_int_array("SideIndex", c_side));
  cd->AddArray(make_int_array("ArcId", c_arc));
  cd->AddArray(make_int_array("ArcReversed", c_rev));
  cd->AddArray(make_int_array("ArcLeft", c_left));
  cd->AddArray(make_int_array("ArcRight", c_right));
  cd->SetActiveScalars("SegmentId");
  out->GetFieldData()->AddArray(make_int_array("OriginalCorners", original));
  return out;
}

PatchLayout layout_from_polydata(vtkPolyData* data)
{
  if (!data)
  {
    throw InvalidInput("no patch layout");
  }
  const vtkIdType npts = data->GetNumberOfPoints();
  vtkPointData* pd = data->GetPointData();
  vtkDataArray* center = need(pd, "PatchCenter", npts);
  vtkDataArray* site = need(pd, "SiteVertexId", npts);
  vtkDataArray* corner = need(pd, "CornerId", npts);
  vtkDataArray* kind = need(pd, "CornerKind", npts);
  vtkDataArray* mface = need(pd, "CornerMeshFace", npts);
  const CellList cells = cells_of(data);
  const vtkIdType ncells = static_cast<vtkIdType>(cells.lines.size() + cells.polys.size());
  vtkCellData* cd = data->GetCellData();
  vtkDataArray* seg = need(cd, "SegmentId", ncells);
  vtkDataArray* side_index = need(cd, "SideIndex", ncells);
  vtkDataArray* arc_id = need(cd, "ArcId", ncells);
  vtkDataArray* rev = need(cd, "ArcReversed", ncells);
  vtkDataArray* left = need(cd, "ArcLeft", ncells);
  vtkDataArray* right = need(cd, "ArcRight", ncells);
  PatchLayout layout;
  int np = 0, nc = 0;
  for (vtkIdType i = 0; i < npts; ++i)
  {
    np = std::max(np, iv(center, i) + 1);
    nc = std::max(nc, iv(corner, i) + 1);
  }
  layout.patches.resize(np);
  layout.corners.resize(nc);
  for (vtkIdType i = 0; i < npts; ++i)
  {
    double p[3];
    data->GetPoint(i, p);
    if (iv(center, i) >= 0)
    {
      Patch& pa = layout.patches[iv(center, i)];
      pa.segment = iv(center, i);
      pa.site_vertex = iv(site, i);
      pa.center = Vec3(p[0], p[1], p[2]);
    }
    if (iv(corner, i) >= 0)
    {
      PatchCorner& c = layout.corners[iv(corner, i)];
      c.position = Vec3(p[0], p[1], p[2]);
      c.kind = static_cast<CornerKind>(iv(kind, i));
      c.mesh_face = iv(mface, i);
    }
  }
  layout.arcs.resize(cells.lines.size());
  for (size_t l = 0; l < cells.lines.size(); ++l)
  {
    const int a = iv(arc_id, static_cast<vtkIdType>(l));
    if (a < 0 || a >= static_cast<int>(layout.arcs.size()))
    {
      throw InvalidInput("bad ArcId on an arc line");
    }
    PatchArc& arc = layout.arcs[a];
    arc.left = iv(left, static_cast<vtkIdType>(l));
    arc.right = iv(right, static_cast<vtkIdType>(l));
    for (vtkIdType id : cells.lines[l])
    {
      double p[3];
      data->GetPoint(id, p);
      arc.polyline.emplace_back(p[0], p[1], p[2]);
    }
  }
  for (size_t t = 0; t < cells.polys.size(); ++t)
  {
    const vtkIdType cid = static_cast<vtkIdType>(cells.lines.size() + t);
    const std::vector<vtkIdType>& ids = cells.polys[t];
    const int s = iv(seg, cid);
    if (ids.size() != 3 || s < 0 || s >= np || iv(side_index, cid) !=
        static_cast<int>(layout.patches[s].sides.size()))
    {
      throw InvalidInput("bad patch triangle in the layout");
    }
    PatchSide side;
    side.corner0 = static_cast<int>(ids[1]) - np;
    side.corner1 = static_cast<int>(ids[2]) - np;
    side.arc = iv(arc_id, cid);
    side.reversed = iv(rev, cid) != 0;
    if (side.arc < 0 || side.arc >= static_cast<int>(layout.arcs.size()) || side.corner0 < 0 ||
      side.corner1 < 0 || side.corner0 >= nc || side.corner1 >= nc)
    {
      throw InvalidInput("bad patch triangle in the layout");
    }
    PatchArc& arc = layout.arcs[side.arc];
    side.neighbor = side.reversed ? arc.left : arc.right;
    if (side.reversed)
    {
      arc.corner0 = side.corner1;
      arc.corner1 = side.corner0;
    }
    else
    {
      arc.corner0 = side.corner0;
      arc.corner1 = side.corner1;
    }
    layout.patches[s].sides.push_back(side);
    layout.corners[side.corner0].segments.push_back(s);
  }
  for (PatchCorner& c : layout.corners)
  {
    std::sort(c.segments.begin(), c.segments.end());
  }
  vtkDataArray* original = need(data->GetFieldData(), "OriginalCorners", np);
  for (int s = 0; s < np; ++s)
  {
    layout.patches[s].original_corners = iv(original, s);
  }
  return layout;
}

std::vector<double> whole_fit_error(const std::vector<Submesh>& submeshes)
{
  std::size_t iterations = 0;
  double weight = 0;
  for (const Submesh& sm : submeshes)
  {
    iterations = std::max(iterations, sm.fit_error.size());
    weight += sm.fit_error.empty() ? 0 : sm.mesh.num_vertices();
  }
  std::vector<double> whole(iterations, 0.0);
  for (std::size_t k = 0; k < iterations && weight > 0; ++k)
  {
    double sum = 0;
    for (const Submesh& sm : submeshes)
    {
      if (!sm.fit_error.empty())
      {
        // A segment that stopped early keeps its last error.
        const double e = sm.fit_error[std::min(k, sm.fit_error.size() - 1)];
        sum += sm.mesh.num_vertices() * e * e;
      }
    }
    whole[k] = std::sqrt(sum / weight);
  }
  return whole;
}

vtkSmartPointer<vtkPolyData> submeshes_to_polydata(const std::vector<Submesh>& submeshes)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  std::vector<int> cseg, pseg, corner, arc, param, offsets = { 0 };
  std::vector<double> fit_error;
  for (const Submesh& sm : submeshes)
  {
    const vtkIdType base = points->GetNumberOfPoints();
    for (int v = 0; v < sm.mesh.num_vertices(); ++v)
    {
      points->InsertNextPoint(sm.mesh.points[v].data());
      pseg.push_back(sm.segment);
      corner.push_back(sm.corner[v]);
      arc.push_back(sm.arc[v]);
      param.push_back(sm.arc_param[v]);
    }
    for (const Face& f : sm.mesh.faces)
    {
      const vtkIdType ids[3] = { base + f[0], base + f[1], base + f[2] };
      polys->InsertNextCell(3, ids);
      cseg.push_back(sm.segment);
    }
    fit_error.insert(fit_error.end(), sm.fit_error.begin(), sm.fit_error.end());
    offsets.push_back(static_cast<int>(fit_error.size()));
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(points);
  out->SetPolys(polys);
  out->GetCellData()->AddArray(make_int_array("SegmentId", cseg));
  out->GetCellData()->SetActiveScalars("SegmentId");
  vtkPointData* pd = out->GetPointData();
  pd->AddArray(make_int_array("SegmentId", pseg));
  pd->AddArray(make_int_array("CornerId", corner));
  pd->AddArray(make_int_array("ArcId", arc));
  pd->AddArray(make_int_array("ArcParam", param));
  out->GetFieldData()->AddArray(make_array("FitError", whole_fit_error(submeshes)));
  out->GetFieldData()->AddArray(make_array("SegmentFitError", fit_error));
  out->GetFieldData()->AddArray(make_int_array("SegmentFitErrorOffsets", offsets));
  return out;
}

std::vector<Submesh> submeshes_from_polydata(vtkPolyData* data)
{
  if (!data)
  {
    throw InvalidInput("no submeshes");
  }
  const vtkIdType npts = data->GetNumberOfPoints();
  vtkPointData* pd = data->GetPointData();
  vtkDataArray* pseg = need(pd, "SegmentId", npts);
  vtkDataArray* corner = need(pd, "CornerId", npts);
  vtkDataArray* arc = need(pd, "ArcId", npts);
  vtkDataArray* param = need(pd, "ArcParam", npts);
  vtkDataArray* offsets = need(data->GetFieldData(), "SegmentFitErrorOffsets", -1);
  vtkDataArray* fit_error = need(data->GetFieldData(), "SegmentFitError", -1);
  const int ns = static_cast<int>(offsets->GetNumberOfTuples()) - 1;
  if (ns < 0)
  {
    throw InvalidInput("array SegmentFitErrorOffsets is empty");
  }
  std::vector<Submesh> out(ns);
  std::vector<int> local(npts, -1);
  for (vtkIdType i = 0; i < npts; ++i)
  {
    const int s = iv(pseg, i);
    if (s < 0 || s >= ns)
    {
      throw InvalidInput("bad SegmentId on a submesh point");
    }
    Submesh& sm = out[s];
    local[i] = sm.mesh.num_vertices();
    double p[3];
    data->GetPoint(i, p);
    sm.mesh.points.emplace_back(p[0], p[1], p[2]);
    sm.corner.push_back(iv(corner, i));
    sm.arc.push_back(iv(arc, i));
    sm.arc_param.push_back(iv(param, i));
  }
  const CellList cells = cells_of(data);
  for (const auto& ids : cells.polys)
  {
    if (ids.size() != 3)
    {
      throw InvalidInput("submesh cells must be triangles");
    }
    const int s = iv(pseg, ids[0]);
    if (iv(pseg, ids[1]) != s || iv(pseg, ids[2]) != s)
    {
      throw InvalidInput("a submesh triangle spans two segments");
    }
    out[s].mesh.faces.push_back({ local[ids[0]], local[ids[1]], local[ids[2]] });
  }
  for (int s = 0; s < ns; ++s)
  {
    out[s].segment = s;
    const int b = iv(offsets, s), e = iv(offsets, s + 1);
    if (b < 0 || e < b || e > fit_error->GetNumberOfTuples())
    {
      throw InvalidInput("bad SegmentFitErrorOffsets");
    }
    for (int i = b; i < e; ++i)
    {
      out[s].fit_error.push_back(fit_error->GetTuple1(i));
    }
  }
  return out;
}

} // namespace bridge
} // namespace srmesh
