// Local isotropic remeshing around the bad triangles (docs/stitching-repair.md, "Bad regions").
#include "stitch/bad_regions.h"

#include "mesh/topology.h"
#include "stitch/band_remesher.h"
#include "stitch/boundary.h"
#include "stitch/feature_relax.h"
#include "stitch/mesh_geometry.h"
#include "stitch/projection.h"
#include "stitch/relaxation.h"

#include <algorithm>
#include <array>

namespace srmesh
{

namespace
{

// Per vertex: a corner of a triangle whose smallest angle is below `bad_angle` degrees; every
// vertex when more than `whole_share` of the triangles have such a corner (0: never).
std::vector<char> bad_seeds(const TriMesh& mesh, double bad_angle, double whole_share)
{
  std::vector<char> bad = vertices_of_bad_triangles(mesh, bad_angle);
  if (whole_share > 0)
  {
    std::size_t touched = 0;
    for (const Face& t : mesh.faces)
    {
      touched += bad[t[0]] || bad[t[1]] || bad[t[2]];
    }
    if (touched > whole_share * mesh.faces.size())
    {
      std::fill(bad.begin(), bad.end(), 1);
    }
  }
  return bad;
}

// Marks the ends of the boundary edges that cut across the input's rim (boundary_edge_distance
// over `tolerance`): the band splits them onto the rim.
void add_far_boundary_seeds(const TriMesh& mesh, const SurfaceProjector& surface,
  double tolerance, std::vector<char>& seeds)
{
  const Topology topo(mesh);
  for (int e = 0; e < topo.num_edges(); ++e)
  {
    const std::array<int, 2>& ab = topo.edge_vertices(e);
    if (topo.is_boundary_edge(e) && (!seeds[ab[0]] || !seeds[ab[1]]) &&
      boundary_edge_distance(surface, mesh.points[ab[0]], mesh.points[ab[1]]) > tolerance)
    {
      seeds[ab[0]] = seeds[ab[1]] = 1;
    }
  }
}

// Per vertex: within `rings` rings of a seed (bad_seeds).
std::vector<char> around_bad_triangles(const TriMesh& mesh, const BadRegionOptions& o)
{
  std::vector<char> band = bad_seeds(mesh, o.bad_angle, o.whole_mesh_share);
  const int rings = o.band.rings;
  const Topology topo(mesh);
  for (int r = 0; r < rings; ++r)
  {
    std::vector<char> next = band;
    for (int v = 0; v < topo.num_vertices(); ++v)
    {
      if (band[v])
      {
        for (const int* w = topo.neighbors_begin(v); w != topo.neighbors_end(v); ++w)
        {
          next[*w] = 1;
        }
      }
    }
    band.swap(next);
  }
  return band;
}

// The input points the guard keeps near the output: the input's vertices, and the centroids of
// its triangles larger than an eighth of the output's mean triangle (a long thin input triangle
// has no vertex where the output could cut into it).
std::vector<Vec3> guard_points(const TriMesh& input, const TriMesh& output)
{
  double area = 0;
  for (const Face& t : output.faces)
  {
    area += 0.5 * face_normal(output, t).norm();
  }
  const double large = area / std::max<std::size_t>(1, output.faces.size()) / 8.0;
  std::vector<Vec3> points = input.points;
  for (const Face& t : input.faces)
  {
    if (0.5 * face_normal(input, t).norm() > large)
    {
      points.push_back((input.points[t[0]] + input.points[t[1]] + input.points[t[2]]) / 3.0);
    }
  }
  return points;
}

// Every vertex smooth, in no region: the band remesher's constraints for a mesh without lines.
FeatureConstraints no_constraints(const TriMesh& mesh)
{
  FeatureConstraints fc;
  const std::size_t n = mesh.points.size();
  fc.kind.assign(n, FeatureConstraints::Smooth);
  fc.chain.assign(n, -1);
  fc.region.assign(n, -1);
  fc.line_neighbors.assign(n, { -1, -1 });
  fc.corner_position.assign(n, Vec3::Zero());
  return fc;
}

// A relaxation move may not leave a triangle with a smallest angle under this (degrees) that
// was larger before.
constexpr double kSliverAngle = 5.0;

// Tangential relaxation of the band alone (along the lines and within the regions when there
// are feature constraints); with a guard a move is made only when it keeps the input points
// near (a boundary vertex's within `rim`, absolute).
void relax_band(TriMesh& mesh, const SurfaceProjector& surface, const FeatureProjector& fp,
  const FeatureConstraints* fc, const BadRegionOptions& o, const std::vector<double>& target,
  InputGuard* guard, double guard_radius, double rim)
{
  const std::vector<char> band = around_bad_triangles(mesh, o);
  RelaxOptions relax;
  relax.iterations = o.band.relax_iterations;
  relax.step = o.band.relax_step;
  relax.fixed.resize(band.size());
  for (std::size_t v = 0; v < band.size(); ++v)
  {
    relax.fixed[v] = !band[v];
  }
  const Topology topo(mesh);
  if (guard)
  {
    guard->assign(mesh, band, guard_radius);
    relax.accept = [&](int v, const Vec3& to) {
      const std::vector<int> faces(topo.vertex_faces_begin(v), topo.vertex_faces_end(v));
      std::vector<std::array<Vec3, 3>> after;
      for (int f : faces)
      {
        std::array<Vec3, 3> t;
        for (int k = 0; k < 3; ++k)
        {
          const int w = mesh.faces[f][k];
          t[k] = w == v ? to : mesh.points[w];
        }
        after.push_back(t);
        // No sliver made worse (the looser guard lets moves reach the input's own slivers).
        const double m = triangle_min_angle(t[0], t[1], t[2]);
        if (m < kSliverAngle && m < face_min_angle(mesh, mesh.faces[f]))
        {
          return false;
        }
      }
      const double tol = o.band.guard_tolerance * target[v];
      // A boundary vertex keeps the input's rim as near as split_far_boundary_edges wants it.
      return guard->keeps(mesh, faces, after,
        topo.is_boundary_vertex(v) ? std::min(tol, rim) : tol, true);
    };
  }
  if (fc)
  {
    relax_with_features(mesh, surface, fp, *fc, relax);
  }
  else
  {
    relax_on_surface(mesh, surface, relax);
  }
}

} // namespace

FeatureBandResult remesh_bad_regions(TriMesh& mesh, const SurfaceProjector& surface,
  const FeatureProjector& fp, FeatureConstraints& fc, const BadRegionOptions& options,
  std::vector<char>* vertex_flags, std::vector<int>* face_data)
{
  FeatureBandResult result;
  // Without line or corner vertices the band relaxes on the whole surface (relax_on_surface).
  const bool lines = fc.any();
  if (options.band.iterations <= 0 || mesh.faces.empty())
  {
    return result;
  }
  if (face_data && face_data->size() != mesh.faces.size())
  {
    face_data = nullptr;
  }
  // Flags made before vertices were added (the far-edge splits) are extended with 0.
  std::vector<char> own_flags;
  if (!vertex_flags || vertex_flags->size() > mesh.points.size())
  {
    vertex_flags = &own_flags;
  }
  vertex_flags->resize(mesh.points.size(), 0);
  std::vector<double> target = smoothed_edge_lengths(mesh, options.band.target_smoothing);
  const std::vector<Vec3> points = guard_points(surface.surface_query().mesh(), mesh);
  InputGuard input_guard(points, surface.surface_query());
  InputGuard* guard = options.band.guard_tolerance > 0 ? &input_guard : nullptr;
  const InputRim input_rim(surface);
  const double rim = rim_tolerance(options.band, surface);
  // No edit of the band reaches farther than two of its longest target edges.
  const double guard_radius = 2.0 * *std::max_element(target.begin(), target.end());
  for (int it = 0; it < options.band.iterations; ++it)
  {
    std::vector<char> seeds = bad_seeds(mesh, options.bad_angle, options.whole_mesh_share);
    if (options.band.boundary_edits && surface.has_boundary())
    {
      add_far_boundary_seeds(mesh, surface, rim, seeds);
    }
    if (std::find(seeds.begin(), seeds.end(), 1) == seeds.end())
    {
      break;
    }
    BandRound round;
    {
      BandRemesher band(mesh, fp, fc, options.band, face_data, target, &seeds, vertex_flags,
        guard);
      band.edit_boundary(surface, input_rim, rim);
      if (guard)
      {
        guard->assign(mesh, band.band(), guard_radius);
      }
      if (it == 0)
      {
        result.band_vertices = band.band_size();
      }
      round = band.run_round(options.band.flip_passes);
      band.compact();
    }
    result.splits += round.splits;
    result.collapses += round.collapses;
    result.flips += round.flips;
    if (options.band.relax_iterations > 0)
    {
      relax_band(mesh, surface, fp, lines ? &fc : nullptr, options, target, guard, guard_radius,
        rim);
    }
    if (round.changes() == 0)
    {
      break;
    }
  }
  return result;
}

FeatureBandResult remesh_bad_regions(TriMesh& mesh, const SurfaceProjector& surface,
  const BadRegionOptions& options, std::vector<char>* vertex_flags, std::vector<int>* face_data)
{
  const FeatureLines no_lines;
  const FeatureProjector fp(surface.surface_query(), no_lines);
  FeatureConstraints fc = no_constraints(mesh);
  return remesh_bad_regions(mesh, surface, fp, fc, options, vertex_flags, face_data);
}

} // namespace srmesh
