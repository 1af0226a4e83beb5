// Local isotropic remeshing of the band around the feature lines (docs/features.md, "Feature
// band").
#include "stitch/feature_band.h"

#include "stitch/band_remesher.h"
#include "stitch/feature_relax.h"
#include "stitch/mesh_geometry.h"

namespace srmesh
{

FeatureBandResult remesh_feature_band(TriMesh& mesh, const SurfaceProjector& surface,
  const FeatureProjector& features, FeatureConstraints& fc, const FeatureBandOptions& options,
  std::vector<int>* face_data)
{
  FeatureBandResult result;
  if (!fc.any() || options.iterations <= 0 || mesh.faces.empty())
  {
    return result;
  }
  if (face_data && face_data->size() != mesh.faces.size())
  {
    face_data = nullptr;
  }
  std::vector<double> target = smoothed_edge_lengths(mesh, options.target_smoothing);
  for (int it = 0; it < options.iterations; ++it)
  {
    int changes = 0;
    {
      BandRemesher band(mesh, features, fc, options, face_data, target);
      if (it == 0)
      {
        result.band_vertices = band.band_size();
      }
      const BandRound round = band.run_round(options.flip_passes);
      result.splits += round.splits;
      result.collapses += round.collapses;
      result.flips += round.flips;
      changes = round.changes();
      band.compact();
    }
    if (options.relax_iterations > 0)
    {
      RelaxOptions relax;
      relax.iterations = options.relax_iterations;
      relax.step = options.relax_step;
      relax_with_features(mesh, surface, features, fc, relax);
    }
    if (changes == 0)
    {
      break;
    }
  }
  return result;
}

} // namespace srmesh
