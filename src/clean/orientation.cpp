// Orientation: every component glued through its face edges is oriented by breadth-first search
// from its first face and then to the majority of its faces; glued edges that the search finds
// inconsistent are cut (the mesh is split there rather than left non-orientable).
#include "clean/clean_internal.h"

namespace srmesh
{
namespace clean_internal
{
namespace
{

// Unglues face edge s from its mate.
void cut(std::vector<int>& mate, int s, CleanResult& r)
{
  const int t = mate[s];
  mate[s] = -1;
  mate[t] = -1;
  ++r.edges_cut_for_orientation;
}

// The flip state (0 keep, 1 flip) of every face from a breadth-first search over the glued
// edges of each component, inverted per component when most of its faces would flip; the glued
// edges that close an inconsistent loop are cut.
std::vector<char> orient_components(const TriMesh& m, std::vector<int>& mate, CleanResult& r)
{
  const int nf = m.num_faces();
  std::vector<char> flip(nf, 0);
  std::vector<int> state(nf, -1), queue, members;
  for (int f0 = 0; f0 < nf; ++f0)
  {
    if (state[f0] >= 0)
    {
      continue;
    }
    state[f0] = 0;
    queue.assign(1, f0);
    members.clear();
    for (std::size_t qi = 0; qi < queue.size(); ++qi)
    {
      const int f = queue[qi];
      members.push_back(f);
      for (int k = 0; k < 3; ++k)
      {
        const int s = 3 * f + k, t = mate[s];
        if (t < 0)
        {
          continue;
        }
        const int g = t / 3;
        const int want = state[f] ^ (same_direction(m, s, t) ? 1 : 0);
        if (state[g] < 0)
        {
          state[g] = want;
          queue.push_back(g);
        }
        else if (state[g] != want)
        {
          cut(mate, s, r);
        }
      }
    }
    int flipped = 0;
    for (int f : members)
    {
      flipped += state[f];
    }
    const bool invert = 2 * flipped > static_cast<int>(members.size());
    for (int f : members)
    {
      flip[f] = static_cast<char>(state[f] ^ (invert ? 1 : 0));
      r.flipped_faces += flip[f];
    }
  }
  return flip;
}

} // namespace

std::vector<char> orient_faces(
  const TriMesh& m, bool orient, std::vector<int>& mate, CleanResult& r)
{
  if (orient)
  {
    return orient_components(m, mate, r);
  }
  const int nf = m.num_faces();
  for (int s = 0; s < 3 * nf; ++s)
  {
    if (mate[s] > s && same_direction(m, s, mate[s]))
    {
      cut(mate, s, r);
    }
  }
  return std::vector<char>(nf, 0);
}

} // namespace clean_internal
} // namespace srmesh
