#include "stitch/feature_flips.h"

#include "quality/quality.h"
#include "stitch/edit_mesh.h"
#include "stitch/feature_constraints.h"
#include "stitch/mesh_geometry.h"
#include "stitch/projection.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_set>

namespace srmesh
{

int flip_with_features(TriMesh& mesh, const FeatureConstraints& fc, const FlipOptions& options)
{
  const double max_min_angle = options.max_min_angle, min_gain = options.min_gain;
  const int passes = options.passes;
  const int nf = mesh.num_faces();
  EdgeMesh em(mesh);
  auto constrained = [&](int v) {
    return v < static_cast<int>(fc.kind.size()) && fc.kind[v] != FeatureConstraints::Smooth;
  };
  std::unordered_set<std::uint64_t> locked;
  for (const auto& e : fc.line_edges)
  {
    locked.insert(edge_key(e[0], e[1]));
  }
  auto can_lose = [&](int v) {
    return em.valence(v) > (em.boundary(v) || constrained(v) ? 3 : 4);
  };
  int flips = 0;
  for (int pass = 0; pass < passes; ++pass)
  {
    int pass_flips = 0;
    for (int f = 0; f < nf; ++f)
    {
      const Face t = mesh.faces[f];
      const Vec3 &p0 = mesh.points[t[0]], &p1 = mesh.points[t[1]], &p2 = mesh.points[t[2]];
      if (triangle_min_angle(p0, p1, p2) >= max_min_angle)
      {
        continue;
      }
      const double l[3] = { (p1 - p0).squaredNorm(), (p2 - p1).squaredNorm(), (p0 - p2).squaredNorm() };
      const int k = static_cast<int>(std::max_element(l, l + 3) - l);
      const int a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
      if (locked.count(edge_key(a, b)))
      {
        continue; // a feature edge: never flipped
      }
      int g, d;
      if (!em.opposite(f, a, b, g, d) || d == c || em.has_edge(c, d) || !can_lose(a) ||
        !can_lose(b))
      {
        continue;
      }
      const Vec3 &pa = mesh.points[a], &pb = mesh.points[b], &pc = mesh.points[c], &pd = mesh.points[d];
      const FlipAngles angles = flip_angles(pa, pb, pc, pd);
      if (angles.after < angles.before + min_gain)
      {
        continue;
      }
      // Near a line stricter than a plain fold test: the new pair must be nearly flat, so an
      // edge is never flipped across a crease.
      const bool near_line = constrained(a) || constrained(b) || constrained(c) || constrained(d);
      if (!flip_keeps_facing(pa, pb, pc, pd, near_line ? kNearLineFlatness : 0.0))
      {
        continue;
      }
      em.flip(f, g, a, b, c, d);
      ++pass_flips;
    }
    flips += pass_flips;
    if (pass_flips == 0)
    {
      break;
    }
  }
  return flips;
}

int absorb_flat_apexes(TriMesh& mesh, const FeatureProjector& features, FeatureConstraints& fc,
  const FlatApexOptions& options)
{
  const double min_apex_angle = options.min_apex_angle;
  EdgeMesh em(mesh);
  const double cos_limit = std::cos(min_apex_angle * kStitchPi / 180.0);
  int absorbed = 0;
  for (std::size_t i = 0; i < fc.line_edges.size(); ++i)
  {
    const int l1 = fc.line_edges[i][0], l2 = fc.line_edges[i][1];
    for (int side = 0; side < 2; ++side)
    {
      const int a = side ? l2 : l1, b = side ? l1 : l2;
      int c = -1, d = -1;
      const int f = em.directed_face(a, b, &c), g = em.directed_face(b, a, &d);
      if (f < 0 || g < 0 || fc.kind[c] != FeatureConstraints::Smooth || em.has_edge(c, d) ||
        em.valence(a) <= 3 || em.valence(b) <= 3)
      {
        continue;
      }
      const Vec3 u = (mesh.points[a] - mesh.points[c]).normalized();
      const Vec3 w = (mesh.points[b] - mesh.points[c]).normalized();
      if (u.dot(w) > cos_limit)
      {
        continue; // apex angle below the limit
      }
      // Flip ab -> cd and put c on the line between a and b.
      const int chain = fc.chain[a] >= 0 ? fc.chain[a] : fc.chain[b];
      const int ch = chain >= 0 ? chain : -1;
      if (ch < 0)
      {
        continue; // an edge between two corners: no chain to put c on
      }
      em.flip(f, g, a, b, c, d);
      mesh.points[c] = features.onto_chain(ch, mesh.points[c]);
      fc.kind[c] = FeatureConstraints::OnLine;
      fc.chain[c] = ch;
      fc.region[c] = -1;
      fc.line_neighbors[c] = { a, b };
      for (int x : { a, b })
      {
        if (fc.kind[x] == FeatureConstraints::OnLine)
        {
          for (int& y : fc.line_neighbors[x])
          {
            if (y == (x == a ? b : a))
            {
              y = c;
            }
          }
        }
      }
      fc.line_edges[i] = { a, c };
      fc.line_edges.push_back({ c, b });
      ++absorbed;
      break;
    }
  }
  return absorbed;
}


} // namespace srmesh
