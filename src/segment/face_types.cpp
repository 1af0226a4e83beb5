// Face and vertex types of a labelling (paper 2.3): the strips and corners the patch builder
// traces.
#include "segment/segmentation.h"

#include <algorithm>

namespace srmesh
{

void classify_faces_and_vertices(const TriMesh& mesh, const std::vector<int>& label,
  std::vector<int>& face_type, std::vector<int>& vertex_type)
{
  face_type.assign(mesh.num_faces(), 1);
  vertex_type.assign(mesh.num_vertices(), 0);
  for (int f = 0; f < mesh.num_faces(); ++f)
  {
    const Face& t = mesh.faces[f];
    const int a = label[t[0]], b = label[t[1]], c = label[t[2]];
    int distinct = 1 + (b != a) + (c != a && c != b);
    face_type[f] = distinct;
  }
  for (int f = 0; f < mesh.num_faces(); ++f)
  {
    if (face_type[f] == 3)
    {
      for (int v : mesh.faces[f])
      {
        vertex_type[v] = 2;
      }
    }
  }
  for (int f = 0; f < mesh.num_faces(); ++f)
  {
    if (face_type[f] == 2)
    {
      for (int v : mesh.faces[f])
      {
        vertex_type[v] = std::max(vertex_type[v], 1);
      }
    }
  }
}

} // namespace srmesh
