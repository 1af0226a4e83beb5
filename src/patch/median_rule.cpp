// Corners added by the paper's median rule (3.1): arcs split at their median point by a corner
// shared by both patches, deficits paired across arcs and by alternating paths first, so that
// every patch reaches options.target_corners.
#include "patch/patch_builder_internal.h"

#include <algorithm>

namespace srmesh
{
namespace patch_internal
{

// Splits arc a at interior point index m (0-based, in the arc's own direction) with a new
// Median corner shared by both patches of the arc. Without interior points the corner goes to
// the middle of the chord, projected onto the surface.
int PatchBuilder::split_arc(int a, int m)
{
  ArcB& arc = arcs_[a];
  CornerB c;
  c.kind = CornerKind::Median;
  ArcB second;
  second.left = arc.left;
  second.right = arc.right;
  if (arc.pts.empty())
  {
    c.position =
      query().closest(0.5 * (corners_[arc.c0].position + corners_[arc.c1].position)).point;
  }
  else
  {
    m = std::max(0, std::min(m, static_cast<int>(arc.pts.size()) - 1));
    c.position = arc.pts[m];
    second.pts.assign(arc.pts.begin() + m + 1, arc.pts.end());
    arc.pts.resize(m);
  }
  corners_.push_back(c);
  const int nc = static_cast<int>(corners_.size()) - 1;
  second.c0 = nc;
  second.c1 = arc.c1;
  const int old_c1 = arc.c1;
  arc.c1 = nc;
  arcs_.push_back(second);
  const int b = static_cast<int>(arcs_.size()) - 1;
  {
    // Arc a now ends at the new corner, the new arc b runs from it to a's old end.
    std::vector<int>& at_end = corner_arcs_[old_c1];
    const auto it = std::find(at_end.begin(), at_end.end(), a);
    if (it != at_end.end())
    {
      at_end.erase(it);
    }
    at_end.push_back(b);
    corner_arcs_.push_back({ a, b });
  }
  ArcB& first = arcs_[a];
  first.length = arc_length(first);
  arcs_[b].length = arc_length(arcs_[b]);
  for (int s : { first.left, first.right })
  {
    if (s < 0)
    {
      continue;
    }
    auto& sides = patches_[s];
    for (size_t i = 0; i < sides.size(); ++i)
    {
      if (sides[i].arc != a)
      {
        continue;
      }
      if (!sides[i].reversed)
      {
        const SideB s1 = { sides[i].c0, nc, a, false };
        const SideB s2 = { nc, sides[i].c1, b, false };
        sides[i] = s1;
        sides.insert(sides.begin() + i + 1, s2);
      }
      else
      {
        const SideB s1 = { sides[i].c0, nc, b, true };
        const SideB s2 = { nc, sides[i].c1, a, true };
        sides[i] = s1;
        sides.insert(sides.begin() + i + 1, s2);
      }
      break;
    }
  }
  return nc;
}

int PatchBuilder::median_index(int k)
{
  // Paper 3.1, 1-based: (k+1)/2 for odd k, k/2+1 for even k.
  return (k % 2 == 1) ? (k + 1) / 2 : k / 2 + 1;
}

// Splits side i of patch s by the median rule in the patch's running direction.
void PatchBuilder::split_side(int s, int i)
{
  const SideB side = patches_[s][i];
  const int k = static_cast<int>(arcs_[side.arc].pts.size());
  const int m1 = median_index(k) - 1; // 0-based in running order
  const int m = side.reversed ? k - 1 - m1 : m1;
  split_arc(side.arc, m);
}

// Splits loops (arcs from a corner to itself) and all but one of the arcs between the same two
// corners, which would be loops and multi-edges of the control mesh.
void PatchBuilder::fix_multi_arcs()
{
  for (int guard = 0; guard < 1000; ++guard)
  {
    bool changed = false;
    std::map<std::pair<int, int>, std::vector<int>> by_pair;
    for (size_t a = 0; a < arcs_.size(); ++a)
    {
      if (!arcs_[a].alive)
      {
        continue;
      }
      if (arcs_[a].c0 == arcs_[a].c1)
      {
        split_arc(static_cast<int>(a), static_cast<int>(arcs_[a].pts.size()) / 2);
        changed = true;
        break;
      }
      by_pair[std::minmax(arcs_[a].c0, arcs_[a].c1)].push_back(static_cast<int>(a));
    }
    if (!changed)
    {
      for (auto& kv : by_pair)
      {
        if (kv.second.size() > 1)
        {
          // Split the one with the most points.
          int best = kv.second[0];
          for (int a : kv.second)
          {
            if (arcs_[a].pts.size() > arcs_[best].pts.size())
            {
              best = a;
            }
          }
          split_arc(best, median_index(static_cast<int>(arcs_[best].pts.size())) - 1);
          changed = true;
          break;
        }
      }
    }
    if (!changed)
    {
      return;
    }
  }
}

// Splits, while one exists, the arc with the most points among those accepted by `want`.
template <class Pred>
void PatchBuilder::split_while(Pred want)
{
  for (int guard = 0; guard < 100000; ++guard)
  {
    int best = -1;
    for (size_t a = 0; a < arcs_.size(); ++a)
    {
      if (arcs_[a].alive && want(arcs_[a]) &&
        (best < 0 || arcs_[a].pts.size() > arcs_[best].pts.size()))
      {
        best = static_cast<int>(a);
      }
    }
    if (best < 0)
    {
      return;
    }
    // Median index counted in the left patch's running direction (the arc's own).
    split_arc(best, median_index(static_cast<int>(arcs_[best].pts.size())) - 1);
  }
}

// The median length of the live arcs.
double PatchBuilder::median_arc_length() const
{
  std::vector<double> lengths;
  for (const ArcB& a : arcs_)
  {
    if (a.alive)
    {
      lengths.push_back(a.length);
    }
  }
  std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
  return lengths[lengths.size() / 2];
}

// Pairs the remaining defects (patches with too few or too many corners) through alternating
// paths in the patch adjacency: a split gives both patches of an arc one corner more, a
// contraction one less, so split, contract, split, ... from a deficient patch fixes it and the
// patch where the path ends (deficient after a split, surplus after a contraction, or a mesh-
// boundary arc), leaving the patches in between unchanged. Breadth-first, short paths only;
// contractions only on arcs shorter than `contract_limit`.
void PatchBuilder::augment_defects()
{
  const double contract_limit = 0.75 * median_arc_length();
  for (int round = 0; round < 2; ++round)
  {
    for (int start = 0; start < num_segments_; ++start)
    {
      if (corners_of(start) == options_.target_corners)
      {
        continue;
      }
      std::vector<PathNode> nodes;
      int boundary_arc = -1;
      const int found = find_alternating_path(start, contract_limit, nodes, boundary_arc);
      if (found >= 0)
      {
        apply_alternating_path(nodes, found, boundary_arc);
      }
    }
  }
}

// Breadth-first search (depth < 5, fewer than 4000 nodes) from patch `start`, alternating
// splits and contractions, for a patch that the last operation fixes, or a mesh-boundary arc to
// split. Fills `nodes` with the search tree and returns the node where the path ends (-1: none);
// `boundary_arc` is the boundary arc that ends it, or -1.
int PatchBuilder::find_alternating_path(
  int start, double contract_limit, std::vector<PathNode>& nodes, int& boundary_arc) const
{
  const int target = options_.target_corners;
  const int e0 = corners_of(start) - target;
  nodes = { { start, -1, -1, e0 < 0 } };
  std::vector<char> seen(num_segments_, 0);
  seen[start] = 1;
  int found = -1;
  for (size_t q = 0; q < nodes.size() && found < 0 && nodes.size() < 4000; ++q)
  {
    const PathNode cur = nodes[q];
    int depth = 0;
    for (int p = static_cast<int>(q); nodes[p].parent >= 0; p = nodes[p].parent)
    {
      ++depth;
    }
    if (depth >= 5)
    {
      continue;
    }
    for (const SideB& side : patches_[cur.patch])
    {
      const ArcB& arc = arcs_[side.arc];
      const int other = arc.left == cur.patch ? arc.right : arc.left;
      if (cur.split_next)
      {
        if (arc.pts.size() < 3)
        {
          continue;
        }
        if (other < 0)
        {
          found = static_cast<int>(q);
          boundary_arc = side.arc;
          break;
        }
        if (seen[other])
        {
          continue;
        }
        nodes.push_back({ other, static_cast<int>(q), side.arc, false });
        seen[other] = 1;
        if (corners_of(other) < target)
        {
          found = static_cast<int>(nodes.size()) - 1;
          break;
        }
      }
      else
      {
        if (other < 0 || seen[other] || arc.length >= contract_limit ||
          corners_of(cur.patch) <= 3 || corners_of(other) <= 3 ||
          !can_contract(side.arc))
        {
          continue;
        }
        nodes.push_back({ other, static_cast<int>(q), side.arc, true });
        seen[other] = 1;
        if (corners_of(other) > target)
        {
          found = static_cast<int>(nodes.size()) - 1;
          break;
        }
      }
    }
  }
  return found;
}

// Applies the operations of the path ending at node `found`, from the start; stops at a
// contraction that is no longer valid.
void PatchBuilder::apply_alternating_path(
  const std::vector<PathNode>& nodes, int found, int boundary_arc)
{
  std::vector<std::pair<int, bool>> ops; // arc, split?
  if (boundary_arc >= 0)
  {
    ops.push_back({ boundary_arc, true });
  }
  for (int p = found; nodes[p].parent >= 0; p = nodes[p].parent)
  {
    ops.push_back({ nodes[p].arc, !nodes[p].split_next });
  }
  std::reverse(ops.begin(), ops.end());
  if (boundary_arc >= 0)
  {
    // the boundary split is the last operation
    std::rotate(ops.begin(), ops.begin() + 1, ops.end());
  }
  for (const auto& op : ops)
  {
    if (op.second)
    {
      split_arc(op.first, median_index(static_cast<int>(arcs_[op.first].pts.size())) - 1);
    }
    else if (!try_contract(op.first))
    {
      break;
    }
  }
}

// The paper's median rule (3.1), with the added corner shared by both patches of the arc.
// Deficits are paired first (an arc whose two patches both lack corners, or a mesh-boundary
// arc), largest gap first; patches with too many corners lose their shortest arc when the
// neighbour has too many as well; what is left gets the paper's plain rule.
void PatchBuilder::apply_median_rule()
{
  if (options_.prefer_deficient_neighbors)
  {
    split_paired_deficits();
    contract_surplus_pairs();
    augment_defects();
  }
  split_remaining_deficits();
}

// Splits, most points first, the arcs whose two patches (or only patch, on the mesh boundary)
// both lack corners: one split serves two deficits.
void PatchBuilder::split_paired_deficits()
{
  const int target = options_.target_corners;
  split_while([&](const ArcB& a) {
    return corners_of(a.left) < target && (a.right < 0 || corners_of(a.right) < target);
  });
}

// Contracts, shortest first, the arcs shorter than 0.75 x the median arc length between two
// patches that both have surplus corners.
void PatchBuilder::contract_surplus_pairs()
{
  const int target = options_.target_corners;
  const double limit = 0.75 * median_arc_length();
  std::vector<int> order;
  for (size_t a = 0; a < arcs_.size(); ++a)
  {
    order.push_back(static_cast<int>(a));
  }
  std::stable_sort(order.begin(), order.end(),
    [&](int a, int b) { return arcs_[a].length < arcs_[b].length; });
  for (int a : order)
  {
    const ArcB& arc = arcs_[a];
    if (arc.alive && arc.right >= 0 && arc.length < limit && corners_of(arc.left) > target &&
      corners_of(arc.right) > target)
    {
      try_contract(a);
    }
  }
}

// The paper's plain rule: while a patch lacks corners, its side with the most points is split
// at its median point.
void PatchBuilder::split_remaining_deficits()
{
  const int target = options_.target_corners;
  for (int s = 0; s < num_segments_; ++s)
  {
    while (corners_of(s) < target)
    {
      const auto& sides = patches_[s];
      int best = -1;
      size_t best_k = 0;
      for (size_t i = 0; i < sides.size(); ++i)
      {
        const size_t k = arcs_[sides[i].arc].pts.size();
        if (best < 0 || k > best_k)
        {
          best_k = k;
          best = static_cast<int>(i);
        }
      }
      split_side(s, best);
    }
  }
}

} // namespace patch_internal
} // namespace srmesh
