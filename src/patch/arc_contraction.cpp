// Short arcs contracted: the two corners of an arc merge when that keeps every patch a polygon
// with distinct corners and the control mesh free of loops and multi-edges.
#include "patch/patch_builder_internal.h"

#include <algorithm>
#include <iterator>
#include <numeric>

namespace srmesh
{
namespace patch_internal
{

// Segments with a side starting at corner c. Every side runs along an arc between its two
// corners, so only the patches of the arcs at c are looked at.
std::set<int> PatchBuilder::corner_segments(int c) const
{
  std::set<int> out;
  for (int a : corner_arcs_[c])
  {
    for (int s : { arcs_[a].left, arcs_[a].right })
    {
      if (s < 0 || out.count(s))
      {
        continue;
      }
      for (const SideB& side : patches_[s])
      {
        if (side.c0 == c)
        {
          out.insert(s);
          break;
        }
      }
    }
  }
  return out;
}

// Whether patch s has two sides starting at the same corner.
bool PatchBuilder::patch_has_corner_twice(int s) const
{
  std::set<int> seen;
  for (const SideB& side : patches_[s])
  {
    if (!seen.insert(side.c0).second)
    {
      return true;
    }
  }
  return false;
}

// Whether contracting arc a keeps the layout valid.
bool PatchBuilder::can_contract(int a) const
{
  const ArcB& arc = arcs_[a];
  if (arc.c0 == arc.c1)
  {
    return false;
  }
  const CornerB& k0 = corners_[arc.c0];
  const CornerB& k1 = corners_[arc.c1];
  if (k0.kind == CornerKind::Boundary && k1.kind == CornerKind::Boundary)
  {
    return false;
  }
  std::set<int> s0 = corner_segments(arc.c0), s1 = corner_segments(arc.c1);
  std::set<int> common;
  std::set_intersection(s0.begin(), s0.end(), s1.begin(), s1.end(),
    std::inserter(common, common.begin()));
  std::set<int> expected = { arc.left };
  if (arc.right >= 0)
  {
    expected.insert(arc.right);
  }
  if (common != expected)
  {
    return false;
  }
  for (int s : expected)
  {
    if (patches_[s].size() < 4)
    {
      return false;
    }
  }
  // Another arc between the same two corners would become a loop, and a corner joined to both
  // would be joined twice to the merged corner (a multi-edge in the control mesh).
  // The corners joined to corner c by arcs other than a; false when one of them is parallel to a.
  const auto other_ends = [&](int c, std::set<int>& ends) {
    for (int b : corner_arcs_[c])
    {
      if (b == a || !arcs_[b].alive)
      {
        continue;
      }
      const ArcB& o = arcs_[b];
      if ((o.c0 == arc.c0 && o.c1 == arc.c1) || (o.c0 == arc.c1 && o.c1 == arc.c0))
      {
        return false;
      }
      ends.insert(o.c0 == c ? o.c1 : o.c0);
    }
    return true;
  };
  std::set<int> n0, n1;
  if (!other_ends(arc.c0, n0) || !other_ends(arc.c1, n1))
  {
    return false;
  }
  for (int x : n0)
  {
    if (n1.count(x))
    {
      return false;
    }
  }
  return true;
}

// Contracts arc a: corner c1 merges into c0.
bool PatchBuilder::try_contract(int a)
{
  if (!arcs_[a].alive || !can_contract(a))
  {
    return false;
  }
  const ArcB& arc = arcs_[a];
  const CornerB k0 = corners_[arc.c0];
  const CornerB k1 = corners_[arc.c1];
  std::set<int> expected = { arc.left };
  if (arc.right >= 0)
  {
    expected.insert(arc.right);
  }
  const int keep = arc.c0, drop = arc.c1;
  // The patches with a side at the dropped corner (before the arc's sides go: a side ending
  // at it is followed by one starting at it).
  std::set<int> touched = corner_segments(drop);
  touched.insert(expected.begin(), expected.end());
  if (k1.kind == CornerKind::Boundary)
  {
    corners_[keep].position = k1.position;
    corners_[keep].kind = CornerKind::Boundary;
  }
  else if (k0.kind != CornerKind::Boundary)
  {
    corners_[keep].position = query().closest(0.5 * (k0.position + k1.position)).point;
  }
  corners_[drop].alive = false;
  arcs_[a].alive = false;
  for (int s : expected)
  {
    auto& sides = patches_[s];
    sides.erase(std::remove_if(sides.begin(), sides.end(),
                  [a](const SideB& side) { return side.arc == a; }),
      sides.end());
  }
  for (int s : touched)
  {
    for (SideB& side : patches_[s])
    {
      if (side.c0 == drop)
      {
        side.c0 = keep;
      }
      if (side.c1 == drop)
      {
        side.c1 = keep;
      }
    }
  }
  std::vector<int>& at_keep = corner_arcs_[keep];
  for (int b : corner_arcs_[drop])
  {
    ArcB& o = arcs_[b];
    if (o.c0 == drop)
    {
      o.c0 = keep;
    }
    if (o.c1 == drop)
    {
      o.c1 = keep;
    }
    at_keep.push_back(b);
  }
  corner_arcs_[drop].clear();
  return true;
}

// Contracts, shortest first, the arcs shorter than options.merge_ratio x the median arc length.
void PatchBuilder::merge_short_arcs()
{
  if (options_.merge_ratio <= 0.0 || arcs_.empty())
  {
    return;
  }
  std::vector<double> lengths;
  for (const ArcB& a : arcs_)
  {
    lengths.push_back(a.length);
  }
  std::vector<double> sorted = lengths;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double threshold = options_.merge_ratio * sorted[sorted.size() / 2];
  std::vector<int> order(arcs_.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(
    order.begin(), order.end(), [&](int a, int b) { return lengths[a] < lengths[b]; });
  for (int a : order)
  {
    if (lengths[a] >= threshold)
    {
      break;
    }
    if (arcs_[a].alive)
    {
      try_contract(a);
    }
  }
}

} // namespace patch_internal
} // namespace srmesh
