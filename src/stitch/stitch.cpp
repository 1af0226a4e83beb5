#include "stitch/stitch.h"

#include "mesh/topology.h"

#include <algorithm>
#include <exception>
#include <thread>
#include <map>
#include <numeric>

namespace srmesh
{

std::vector<Face> qr_strip(const std::vector<int>& a, const std::vector<int>& b)
{
  if (a.size() < 2 && b.size() < 2)
  {
    return {};
  }
  if (a.empty() || b.empty())
  {
    throw InvalidParameter("a strip needs two non-empty polylines");
  }
  const bool a_long = a.size() >= b.size();
  const std::vector<int>& lng = a_long ? a : b;
  const std::vector<int>& sht = a_long ? b : a;
  const int L1 = static_cast<int>(lng.size()), L2 = static_cast<int>(sht.size());
  const int Q = L1 / L2; // eq. 9
  const int R = L1 % L2; // eq. 10
  const int n_long_edges = L1 - 1;
  const int n_short_edges = L2 - 1;
  // Edges of the long side headed by each vertex of the short side: Q each ("direct" faces),
  // the last one takes the R - 1 left over ("remained" faces); with R == 0 it takes Q - 1.
  std::vector<int> count(L2, Q);
  count[L2 - 1] += R - 1;
  std::vector<Face> faces;
  faces.reserve(n_long_edges + n_short_edges);
  int i = 0;
  for (int j = 0; j < L2; ++j)
  {
    for (int t = 0; t < count[j] && i < n_long_edges; ++t, ++i)
    {
      faces.push_back({ lng[i + 1], lng[i], sht[j] }); // direct / remained face
    }
    if (j < n_short_edges)
    {
      faces.push_back({ sht[j], sht[j + 1], lng[i] }); // between face
    }
  }
  for (; i < n_long_edges; ++i)
  {
    faces.push_back({ lng[i + 1], lng[i], sht[L2 - 1] });
  }
  if (!a_long)
  {
    // The faces above use the long side's edges backwards; here that is b, but the contract
    // is that a's edges are used backwards: flip every face.
    for (Face& f : faces)
    {
      std::swap(f[1], f[2]);
    }
  }
  return faces;
}

namespace
{

struct Assembly
{
  std::vector<Vec3> sum;
  std::vector<int> count;
  std::vector<Face> faces;
  std::vector<int> face_segment;
  int add_vertex()
  {
    sum.emplace_back(Vec3::Zero());
    count.push_back(0);
    return static_cast<int>(sum.size()) - 1;
  }
};

// Vertices of submesh `sub` along arc `arc` ordered from the arc's corner0 to corner1.
std::vector<int> arc_vertices(const Submesh& sub, const PatchArc& arc, int arc_id, int levels_n)
{
  std::vector<int> seq(levels_n + 1, -1);
  for (int v = 0; v < sub.mesh.num_vertices(); ++v)
  {
    if (sub.corner[v] == arc.corner0)
    {
      seq[0] = v;
    }
    else if (sub.corner[v] == arc.corner1)
    {
      seq[levels_n] = v;
    }
    else if (sub.arc[v] == arc_id && sub.arc_param[v] > 0 && sub.arc_param[v] < levels_n)
    {
      seq[sub.arc_param[v]] = v;
    }
  }
  return seq;
}

// The edge {u, v} as the faces use it (u -> v or v -> u).
std::pair<int, int> directed_edge(const std::vector<Face>& faces, int u, int v)
{
  for (const Face& f : faces)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (f[k] == u && f[(k + 1) % 3] == v)
      {
        return { u, v };
      }
      if (f[k] == v && f[(k + 1) % 3] == u)
      {
        return { v, u };
      }
    }
  }
  throw ProcessingError("strip does not reach its corner");
}

void check_submesh(const Submesh& s)
{
  const std::size_t n = s.mesh.points.size();
  if (s.corner.size() != n || s.arc.size() != n || s.arc_param.size() != n)
  {
    throw ProcessingError("submesh of segment " + std::to_string(s.segment) +
      " has per-vertex tags of the wrong size");
  }
}

} // namespace

// Safety net: a triangle of (near) zero area left after all the above (e.g. an interior vertex
// projected onto a straight stretch of the input boundary between two boundary vertices) gets
// its interior vertices moved to the centroid of their neighbours, off the surface by a
// fraction of an edge. Returns the number of vertices moved.
int fix_degenerate_triangles(TriMesh& mesh, const SurfaceProjector* surface)
{
  const double diag = bounding_box_diagonal(mesh.points);
  const double tiny = 1e-10 * diag * diag;
  const Topology topo(mesh);
  int moved = 0;
  for (int pass = 0; pass < 3; ++pass)
  {
    bool any = false;
    for (const Face& f : mesh.faces)
    {
      const Vec3 n = (mesh.points[f[1]] - mesh.points[f[0]]).cross(mesh.points[f[2]] - mesh.points[f[0]]);
      if (n.norm() > tiny)
      {
        continue;
      }
      any = true;
      for (int v : f)
      {
        if (topo.is_boundary_vertex(v))
        {
          continue;
        }
        Vec3 c = Vec3::Zero();
        for (const int* w = topo.neighbors_begin(v); w != topo.neighbors_end(v); ++w)
        {
          c += mesh.points[*w];
        }
        c /= std::max(1, topo.valence(v));
        mesh.points[v] = c;
        if (surface)
        {
          // Back onto the surface when that leaves every triangle of v a non-zero area (an
          // unprojected centroid can be far off a strongly curved surface).
          const Vec3 on = surface->onto_surface(c).point;
          mesh.points[v] = on;
          for (const int* g = topo.vertex_faces_begin(v); g != topo.vertex_faces_end(v); ++g)
          {
            const Face& t = mesh.faces[*g];
            if ((mesh.points[t[1]] - mesh.points[t[0]]).cross(mesh.points[t[2]] - mesh.points[t[0]]).norm() <= tiny)
            {
              mesh.points[v] = c;
              break;
            }
          }
        }
        ++moved;
        break;
      }
    }
    if (!any)
    {
      break;
    }
  }
  return moved;
}

StitchResult stitch_submeshes(const TriMesh& input, const PatchLayout& layout,
  const std::vector<Submesh>& submeshes, const StitchOptions& options)
{
  validate_mesh(input);
  if (submeshes.empty())
  {
    throw InvalidInput("no submeshes to stitch");
  }
  for (const Submesh& s : submeshes)
  {
    check_submesh(s);
  }
  StitchResult result;
  Assembly as;
  const int n_arcs = static_cast<int>(layout.arcs.size());
  // Subdivision count of an arc: the largest arc parameter seen + 1 (2^L).
  int max_param = 0;
  for (const Submesh& s : submeshes)
  {
    for (int p : s.arc_param)
    {
      max_param = std::max(max_param, p);
    }
  }
  const int arc_n = max_param + 1;

  if (options.mode == StitchMode::MergeMidCurve)
  {
    std::vector<int> corner_gid(layout.corners.size(), -1);
    std::map<std::pair<int, int>, int> arc_gid;
    for (const Submesh& s : submeshes)
    {
      std::vector<int> gid(s.mesh.points.size());
      for (std::size_t v = 0; v < gid.size(); ++v)
      {
        int g;
        if (s.corner[v] >= 0)
        {
          if (s.corner[v] >= static_cast<int>(corner_gid.size()))
          {
            throw ProcessingError("submesh refers to corner " + std::to_string(s.corner[v]) +
              " the layout does not have");
          }
          int& slot = corner_gid[s.corner[v]];
          if (slot < 0)
          {
            slot = as.add_vertex();
          }
          g = slot;
        }
        else if (s.arc[v] >= 0)
        {
          auto it = arc_gid.emplace(std::make_pair(s.arc[v], s.arc_param[v]), -1).first;
          if (it->second < 0)
          {
            it->second = as.add_vertex();
          }
          g = it->second;
        }
        else
        {
          g = as.add_vertex();
        }
        gid[v] = g;
        as.sum[g] += s.mesh.points[v];
        as.count[g] += 1;
      }
      for (const Face& f : s.mesh.faces)
      {
        as.faces.push_back({ gid[f[0]], gid[f[1]], gid[f[2]] });
        as.face_segment.push_back(s.segment);
      }
    }
    // Every interior arc vertex must come from exactly the two patches of the arc.
    for (const auto& kv : arc_gid)
    {
      if (kv.first.first < 0 || kv.first.first >= n_arcs)
      {
        throw ProcessingError("submesh refers to an arc the layout does not have");
      }
      const PatchArc& arc = layout.arcs[kv.first.first];
      const int expected = arc.right >= 0 ? 2 : 1;
      if (as.count[kv.second] != expected)
      {
        throw ProcessingError("the submeshes of segments " + std::to_string(arc.left) + " and " +
          std::to_string(arc.right) + " do not match along their shared side");
      }
      ++result.merged_vertices;
    }
    for (std::size_t c = 0; c < corner_gid.size(); ++c)
    {
      if (corner_gid[c] >= 0 && as.count[corner_gid[c]] > 1)
      {
        result.merged_vertices += as.count[corner_gid[c]] - 1;
      }
    }
  }
  else
  {
    // Paper strips: every submesh keeps its own vertices; strips and corner faces join them.
    std::vector<std::vector<int>> gid(submeshes.size());
    std::vector<int> sub_of_segment;
    for (std::size_t k = 0; k < submeshes.size(); ++k)
    {
      const Submesh& s = submeshes[k];
      if (s.segment >= static_cast<int>(sub_of_segment.size()))
      {
        sub_of_segment.resize(s.segment + 1, -1);
      }
      sub_of_segment[s.segment] = static_cast<int>(k);
      gid[k].resize(s.mesh.points.size());
      for (std::size_t v = 0; v < gid[k].size(); ++v)
      {
        gid[k][v] = as.add_vertex();
        as.sum[gid[k][v]] = s.mesh.points[v];
        as.count[gid[k][v]] = 1;
      }
      for (const Face& f : s.mesh.faces)
      {
        as.faces.push_back({ gid[k][f[0]], gid[k][f[1]], gid[k][f[2]] });
        as.face_segment.push_back(s.segment);
      }
    }
    auto sub_index = [&](int segment) {
      if (segment < 0 || segment >= static_cast<int>(sub_of_segment.size()) ||
        sub_of_segment[segment] < 0)
      {
        throw ProcessingError("no submesh for segment " + std::to_string(segment));
      }
      return sub_of_segment[segment];
    };
    // Strip end edges at every corner, to close the corner holes afterwards.
    std::map<int, std::vector<std::pair<int, int>>> corner_edges;
    for (int a_id = 0; a_id < n_arcs; ++a_id)
    {
      const PatchArc& arc = layout.arcs[a_id];
      if (arc.right < 0)
      {
        continue;
      }
      const int kl = sub_index(arc.left), kr = sub_index(arc.right);
      std::vector<int> a = arc_vertices(submeshes[kl], arc, a_id, arc_n);
      std::vector<int> b = arc_vertices(submeshes[kr], arc, a_id, arc_n);
      if (std::count(a.begin(), a.end(), -1) || std::count(b.begin(), b.end(), -1))
      {
        throw ProcessingError("the submeshes of segments " + std::to_string(arc.left) + " and " +
          std::to_string(arc.right) + " lack vertices along their shared side");
      }
      for (int& v : a)
      {
        v = gid[kl][v];
      }
      for (int& v : b)
      {
        v = gid[kr][v];
      }
      // The left patch runs the arc corner0 -> corner1 counter-clockwise, so its faces use the
      // arc's edges forwards and the strip must use them backwards: exactly qr_strip's contract.
      std::vector<Face> strip = qr_strip(a, b);
      for (const Face& f : strip)
      {
        as.faces.push_back(f);
        as.face_segment.push_back(-1);
      }
      result.strip_faces += static_cast<int>(strip.size());
      // End edges of the strip, oriented as the strip's faces use them.
      corner_edges[arc.corner0].push_back(directed_edge(strip, a.front(), b.front()));
      corner_edges[arc.corner1].push_back(directed_edge(strip, a.back(), b.back()));
    }
    for (auto& kv : corner_edges)
    {
      // The hole uses every end edge backwards: chain v -> u.
      std::map<int, int> next;
      for (const auto& e : kv.second)
      {
        next[e.second] = e.first;
      }
      if (next.size() < 3)
      {
        continue; // two patches (median or boundary corner): no hole
      }
      std::vector<int> loop;
      int v = next.begin()->first;
      for (std::size_t guard = 0; guard <= next.size(); ++guard)
      {
        loop.push_back(v);
        auto it = next.find(v);
        if (it == next.end())
        {
          loop.clear();
          break;
        }
        v = it->second;
        if (v == loop.front())
        {
          break;
        }
      }
      if (loop.size() != next.size())
      {
        continue; // an open fan at a boundary corner
      }
      for (std::size_t k = 1; k + 1 < loop.size(); ++k)
      {
        as.faces.push_back({ loop[0], loop[k], loop[k + 1] });
        as.face_segment.push_back(-1);
        ++result.corner_faces;
      }
    }
  }
  report_progress(options.progress, 0.2);

  // Positions: the mean of the merged submesh vertices (the mid-curve on shared arcs).
  TriMesh& out = result.mesh;
  out.points.resize(as.sum.size());
  for (std::size_t g = 0; g < as.sum.size(); ++g)
  {
    out.points[g] = as.sum[g] / std::max(1, as.count[g]);
  }
  out.faces = std::move(as.faces);
  result.face_segment = std::move(as.face_segment);

  const Topology topo(out);
  const Topology in_topo(input);
  if (!topo.is_manifold())
  {
    throw ProcessingError("stitched mesh is not manifold (" +
      std::to_string(topo.num_nonmanifold_edges()) + " non-manifold edges, " +
      std::to_string(topo.num_nonmanifold_vertices()) + " non-manifold vertices)");
  }
  if (topo.euler_characteristic() != in_topo.euler_characteristic() ||
    topo.boundary_loops().size() != in_topo.boundary_loops().size())
  {
    throw ProcessingError("stitched mesh has Euler characteristic " +
      std::to_string(topo.euler_characteristic()) + " and " +
      std::to_string(topo.boundary_loops().size()) + " boundary loops, the input " +
      std::to_string(in_topo.euler_characteristic()) + " and " +
      std::to_string(in_topo.boundary_loops().size()));
  }

  const SurfaceProjector projector(input);
  if (options.project)
  {
    for (int v = 0; v < out.num_vertices(); ++v)
    {
      if (topo.is_boundary_vertex(v) && projector.has_boundary())
      {
        out.points[v] = projector.onto_boundary(out.points[v]);
      }
      else
      {
        out.points[v] = projector.onto_surface(out.points[v]).point;
      }
    }
  }
  report_progress(options.progress, 0.3);
  // Feature-preserving finish (stitch/features.h) on a copy; the ordinary one below runs too
  // and the better of the two is kept (prefer_features).
  // It runs on a second thread while the ordinary finish runs here (both only read the input
  // and the projector; each is deterministic, so the result does not depend on timing).
  StitchResult featured;
  featured.mesh = out;
  featured.face_segment = result.face_segment; // the band remeshing keeps it per face
  bool have_featured = false;
  std::exception_ptr featured_error;
  std::thread feature_thread([&]() {
    try
    {
      have_featured = options.project &&
        finish_with_features(featured.mesh, input, projector, options, featured);
    }
    catch (...)
    {
      featured_error = std::current_exception();
    }
  });
  // Joined on every way out of this scope (an exception of the ordinary finish included).
  struct Joiner
  {
    std::thread& t;
    ~Joiner()
    {
      if (t.joinable())
      {
        t.join();
      }
    }
  } joiner{ feature_thread };
  RelaxOptions relax = options.relax;
  if (options.progress)
  {
    relax.progress = [&](double f) { return options.progress(0.3 + 0.5 * f); };
  }
  result.relax_rejected_moves = relax_on_surface(out, projector, relax).moves_rejected;
  if (options.flip && relax.iterations > 0)
  {
    result.flips = flip_bad_edges(out, options.flips);
    if (result.flips > 0)
    {
      relax.iterations = std::max(1, relax.iterations / 2);
      if (options.progress)
      {
        relax.progress = [&](double f) { return options.progress(0.8 + 0.2 * f); };
      }
      result.relax_rejected_moves += relax_on_surface(out, projector, relax).moves_rejected;
    }
  }
  result.snap = snap_to_missed_points(out, input, options.snap);
  if (result.snap.snapped > 0 && options.relax.iterations > 0)
  {
    // Re-shape the triangles around the snapped vertices, which stay where they are.
    RelaxOptions after = options.relax;
    after.iterations = std::max(1, options.relax.iterations / 2);
    after.fixed = result.snap.moved;
    result.relax_rejected_moves += relax_on_surface(out, projector, after).moves_rejected;
  }
  if (options.flip)
  {
    // Last repairs of the few triangles still badly shaped: flips of the worst only (under
    // 10 degrees: flipping more after snapping costs regularity), then vertex moves that
    // maximise the smallest angle around the bad ones (these may move snapped vertices back
    // onto the surface when their triangles are under 20 degrees).
    FlipOptions last = options.flips;
    last.max_min_angle = std::min(last.max_min_angle, 10.0);
    result.flips += flip_bad_edges(out, last);
    optimize_bad_triangles(out, projector, 20.0, 4);
    // Edges cutting across grooves and ridges of the input, then the local repair of every
    // triangle still under 30 degrees (docs/stitching-repair.md).
    const FarEdgeResult far = flip_far_edges(out, projector, options.far_edges, &result.face_segment);
    result.far_edge_flips = far.flips;
    result.far_edge_splits = far.splits;
    RepairOptions repair;
    repair.fixed = result.snap.moved;
    if (!repair.fixed.empty())
    {
      repair.fixed.resize(out.points.size(), 0); // vertices added by splits may move
    }
    result.repair = repair_bad_triangles(out, projector, repair);
    if (options.second_snap && options.snap.threshold > 0)
    {
      // The repaired rings leave room: snap once more the points still missed by more than
      // the partial threshold, at most 0.5 % of the vertices (at least 5; a partially snapped
      // vertex may go farther), then repair around the new snaps.
      SnapOptions second = options.snap;
      second.threshold = std::max(second.threshold, second.partial_threshold);
      second.max_snaps = std::max(5, out.num_vertices() / 200);
      const SnapResult again = snap_to_missed_points(out, input, second);
      if (again.snapped > 0)
      {
        result.snap.snapped += again.snapped;
        result.snap.partial += again.partial;
        result.snap.max_distance_after = again.max_distance_after;
        for (std::size_t v = 0; v < again.moved.size() && v < repair.fixed.size(); ++v)
        {
          repair.fixed[v] = repair.fixed[v] || again.moved[v];
        }
        if (repair.fixed.empty())
        {
          repair.fixed = again.moved;
        }
        // This time the snapped vertices may shift a little (a fifth of their mean edge) in
        // their tangent plane: the triangles around snapped tips get repaired too.
        repair.fixed_radius = 0.2;
        const RepairResult r2 = repair_bad_triangles(out, projector, repair);
        result.repair.moves += r2.moves;
        result.repair.flips += r2.flips;
        result.repair.bad_after = r2.bad_after;
        result.repair.min_angle_after = r2.min_angle_after;
      }
    }
  }
  result.boundary_apexes = absorb_boundary_apexes(out, projector, 150.0, &result.face_segment);
  result.boundary_splits =
    split_far_boundary_edges(out, projector, 0.004, 12.0, 2, &result.face_segment);
  result.unprojected_fixes = fix_degenerate_triangles(out, &projector);
  feature_thread.join();
  if (featured_error)
  {
    std::rethrow_exception(featured_error);
  }
  result.feature_chains = featured.feature_chains;
  result.feature_chains_skipped = featured.feature_chains_skipped;
  if (have_featured)
  {
    featured.unprojected_fixes = fix_degenerate_triangles(featured.mesh, &projector);
    const FinishScore fs = score_finish(input, featured.mesh);
    const FinishScore ps = score_finish(input, out);
    if (prefer_features(fs, ps))
    {
      out = std::move(featured.mesh);
      result.face_segment = std::move(featured.face_segment);
      result.relax_rejected_moves = featured.relax_rejected_moves;
      result.flips = featured.flips;
      result.snap = featured.snap;
      result.repair = featured.repair;
      result.far_edge_flips = 0;
      result.far_edge_splits = 0;
      result.unprojected_fixes = featured.unprojected_fixes;
      result.feature_vertices = featured.feature_vertices;
      result.features_used = true;
      result.band_splits = featured.band_splits;
      result.band_collapses = featured.band_collapses;
      result.band_flips = featured.band_flips;
      result.boundary_apexes = featured.boundary_apexes;
      result.boundary_splits = featured.boundary_splits;
    }
  }
  report_progress(options.progress, 1.0);
  return result;
}

} // namespace srmesh
