<?xml version="1.0"?>
<!-- Server-manager description of the SRMesh::Filters classes (ParaView 5.11 does not generate
     it from the module). Defaults and ranges are the ones of filters/vtkSR*.h; keep them in step.
     The labels give the paraview.simple names (SRRemesher, SRClean, ...). -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SRRemesher" class="vtkSRRemesher" label="SR Remesher">
      <Documentation short_help="Curvature-adapted semi-regular remeshing: the whole method (srmesh remesh)." long_help="Curvature-adapted semi-regular remeshing: the whole method (srmesh remesh).">Cleans the input, segments it into curvature-adapted disks, builds one patch per segment, fits Loop subdivision surfaces and stitches them into one watertight semi-regular mesh, with the site count calibrated to TargetVertices. The same mesh as srmesh remesh with the same settings. Output: cell array SegmentId and the run's counts as field data.</Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>Any polygonal surface; polygons are triangulated and the mesh cleaned first.</Documentation>
      </InputProperty>
      <IntVectorProperty name="TargetVertices" command="SetTargetVertices" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Vertices wanted in the output; 0: 30% of the cleaned input's vertices.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfSites" command="SetNumberOfSites" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Greater than 0: exactly this many sites, no calibration to TargetVertices.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Levels" command="SetLevels" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="0" max="5"/>
        <Documentation>Loop subdivision levels per patch (the paper's: 1).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LloydIterations" command="SetLloydIterations" number_of_elements="1" default_values="15">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>Lloyd iterations of the segmentation (the paper's: 15).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Seed of the initial sites; the same seed gives the same output.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="DensityFloor" command="SetDensityFloor" number_of_elements="1" default_values="2" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>CVT density rho = (DensityFloor + min(D / mean D, DensityClamp))^DensityExponent: the floor.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DensityExponent" command="SetDensityExponent" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-06" max="100"/>
        <Documentation>Exponent of the CVT density.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DensityClamp" command="SetDensityClamp" number_of_elements="1" default_values="20" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-06"/>
        <Documentation>Upper clamp of D / mean D in the CVT density.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="StitchMode" command="SetStitchMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Merge mid-curve"/>
          <Entry value="1" text="Paper strips"/>
        </EnumerationDomain>
        <Documentation>How neighbouring patches are joined.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RelaxationIterations" command="SetRelaxationIterations" number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>Tangential relaxation sweeps after stitching.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SnapThreshold" command="SetSnapThreshold" number_of_elements="1" default_values="0.008">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Snap vertices onto input points farther than this fraction of the bounding-box diagonal from the result; 0 disables snapping.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NormalFitRounds" command="SetNormalFitRounds" number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="0" max="100"/>
        <Documentation>Rounds of the fit along the normals (vertices move along their normals towards the least squares of both distances to the input); 0 leaves every vertex on the input.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BadRegionRounds" command="SetBadRegionRounds" number_of_elements="1" default_values="6">
        <IntRangeDomain name="range" min="0" max="100"/>
        <Documentation>Rounds of the local remeshing around the triangles still under 30 degrees after the flips (splits, collapses, valence flips, relaxation; the whole mesh when over a fifth of the triangles touch a bad one; the boundary too, along the input's rim; an edit is refused where an input point would get farther away than half an edge); 0 disables it.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RepairBadTriangles" command="SetRepairBadTriangles" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Edge flips and local repairs of the last bad triangles.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PreserveFeatures" command="SetPreserveFeatures" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Keep sharp creases (dihedral angle over FeatureAngle) as output edge chains.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FeatureAngle" command="SetFeatureAngle" number_of_elements="1" default_values="45">
        <DoubleRangeDomain name="range" min="1" max="179"/>
        <Documentation>Dihedral angle (degrees) above which an edge is a crease.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PinThreshold" command="SetPinThreshold" number_of_elements="1" default_values="0.009">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Pin sites at input points farther than this fraction of the diagonal from the first result and run the later stages again; 0: one pass.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SamplingEdgeRatio" command="SetSamplingEdgeRatio" number_of_elements="1" default_values="2" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>Resample the input before the segmentation: split edges longer than this times the output's edge length, without moving the surface; 0: off.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1024"/>
        <Documentation>Worker threads; 0: all hardware threads. The output is the same for every value.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Connectivity" command="SetConnectivity" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Free"/>
          <Entry value="1" text="Semi-regular"/>
        </EnumerationDomain>
        <Documentation>Free: the finish may flip, split and collapse edges for better triangles. Semi-regular: the output is the Levels-fold 1-to-4 split of a base mesh (second output port), with the point array ParentEdge; stitching only moves vertices.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="KeepStages" command="SetKeepStages" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Keep the stage results of the kept pass (vtkSRRemesher::GetStageOutput; costs memory).</Documentation>
      </IntVectorProperty>
      <OutputPort name="Remeshed" index="0"/>
      <OutputPort name="Base Mesh" index="1"/>
      <Hints>
        <ShowInMenu category="SRMesh"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="SRClean" class="vtkSRClean" label="SR Clean">
      <Documentation short_help="srmesh stage 0: weld, drop degenerate and duplicate faces, split non-manifold parts, orient." long_help="srmesh stage 0: weld, drop degenerate and duplicate faces, split non-manifold parts, orient.">Makes a manifold, consistently oriented triangle mesh; the counts of what was repaired are field data (Clean_*).</Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>Any polygonal surface.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="WeldTolerance" command="SetWeldTolerance" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="0.1"/>
        <Documentation>Points closer than this fraction of the bounding-box diagonal are welded (0: equal positions only).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AreaTolerance" command="SetAreaTolerance" number_of_elements="1" default_values="1e-12">
        <DoubleRangeDomain name="range" min="0" max="0.01"/>
        <Documentation>A triangle with |(b-a)x(c-a)| at most AreaTolerance * diag^2 is degenerate.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MinimumComponentFaces" command="SetMinimumComponentFaces" number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>Components with fewer triangles are dropped (never the largest); 1 keeps all.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Orient" command="SetOrient" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Orient every component consistently (to its majority orientation).</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="SRMesh"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="SRCurvature" class="vtkSRCurvature" label="SR Curvature">
      <Documentation short_help="srmesh stage 1: Gaussian and mean curvature and the curvature density." long_help="srmesh stage 1: Gaussian and mean curvature and the curvature density.">Adds point arrays Gauss_Curvature (angle deficit), Mean_Curvature (cotangent Laplacian), Curvature_Density (|K| + |H|) and Vertex_Area (mixed Voronoi areas, Meyer et al. 2003).</Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A manifold triangle mesh (the output of SR Clean).</Documentation>
      </InputProperty>
      <Hints>
        <ShowInMenu category="SRMesh"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="SRSegmentation" class="vtkSRSegmentation" label="SR Segmentation">
      <Documentation short_help="srmesh stage 2: curvature-adapted centroidal Voronoi segmentation into disks." long_help="srmesh stage 2: curvature-adapted centroidal Voronoi segmentation into disks.">Lloyd relaxation of a centroidal Voronoi tessellation with a density made from the curvature density, then one fast-marching pass labels every vertex with its geodesically nearest site. Adds SegmentId, GeodesicDistance, VertexType, FaceType, SiteVertexId and LloydEnergy.</Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A mesh with the arrays of SR Curvature.</Documentation>
      </InputProperty>
      <IntVectorProperty name="NumberOfSites" command="SetNumberOfSites" number_of_elements="1" default_values="100">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>Number of sites (segments) requested.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LloydIterations" command="SetLloydIterations" number_of_elements="1" default_values="15">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Lloyd relaxation iterations (the paper's: 15).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Seed of the random initial sites; the same seed gives the same output.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="DensityMode" command="SetDensityMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Adapted"/>
          <Entry value="1" text="Paper"/>
        </EnumerationDomain>
        <Documentation>Density form: adapted (default) or the paper's rho = D.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="DensityFloor" command="SetDensityFloor" number_of_elements="1" default_values="2" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Adapted density: floor added to D / mean(D).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DensityExponent" command="SetDensityExponent" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-06" max="100"/>
        <Documentation>Adapted density: exponent.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DensityClamp" command="SetDensityClamp" number_of_elements="1" default_values="20" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-06"/>
        <Documentation>Adapted density: upper clamp of D / mean(D).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaxSplitRounds" command="SetMaxSplitRounds" number_of_elements="1" default_values="64" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>Maximum rounds of site insertion that make every segment a disk.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CreaseAngle" command="SetCreaseAngle" number_of_elements="1" default_values="45">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation>Sharp creases (dihedral angle above this, degrees) get the mean density of the rest; 0: the density as computed (paper).</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="SRMesh"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="SRPatchBuilder" class="vtkSRPatchBuilder" label="SR Patch Builder">
      <Documentation short_help="srmesh stage 3: one conforming polygonal patch per segment (the control mesh)." long_help="srmesh stage 3: one conforming polygonal patch per segment (the control mesh).">Fans every segment's site to its corners, adding corners by the paper's median rule towards TargetCorners; arcs are shared by exactly two patches.</Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The output of SR Segmentation.</Documentation>
      </InputProperty>
      <IntVectorProperty name="TargetCorners" command="SetTargetCorners" number_of_elements="1" default_values="6">
        <IntRangeDomain name="range" min="3" max="12"/>
        <Documentation>Corners every patch should have after the median rule (paper: 6).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MergeRatio" command="SetMergeRatio" number_of_elements="1" default_values="0.35">
        <DoubleRangeDomain name="range" min="0" max="0.95"/>
        <Documentation>Arcs shorter than this fraction of the median arc length are contracted when the layout stays valid; 0: never.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="PreferDeficientNeighbors" command="SetPreferDeficientNeighbors" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Median rule: add corners first on arcs whose neighbour also lacks corners; off: the paper's largest-gap order only.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="SRMesh"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="SRSubdivisionFit" class="vtkSRSubdivisionFit" label="SR Subdivision Fit">
      <Documentation short_help="srmesh stage 4: Loop-subdivide every patch and fit it to its segment." long_help="srmesh stage 4: Loop-subdivide every patch and fit it to its segment.">OpenSubdiv Loop refinement of every patch, fitted to its segment by squared distance minimisation. Output: all fitted submeshes with SegmentId, CornerId, ArcId, ArcParam, FitError and SegmentFitError.</Documentation>
      <InputProperty name="Patches" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The patch layout (output of SR Patch Builder).</Documentation>
      </InputProperty>
      <InputProperty name="Surface" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The segmented mesh (output of SR Segmentation).</Documentation>
      </InputProperty>
      <IntVectorProperty name="Levels" command="SetLevels" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="0" max="6"/>
        <Documentation>Loop subdivision levels of every patch (paper: 1).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaxIterations" command="SetMaxIterations" number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>Cap on the SDM iterations per patch.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Tolerance" command="SetTolerance" number_of_elements="1" default_values="0.001">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Stop when an iteration improves the RMS error by less than this fraction.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TangentWeight" command="SetTangentWeight" number_of_elements="1" default_values="0.2">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>SDM tangent weight (1: point distance).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Fairness" command="SetFairness" number_of_elements="1" default_values="0.0001" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Membrane fairness weight per refined edge.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1" default_values="2" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="64"/>
        <Documentation>Worker threads.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="SRMesh"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="SRStitcher" class="vtkSRStitcher" label="SR Stitcher">
      <Documentation short_help="srmesh stage 5: join the fitted submeshes into one watertight mesh." long_help="srmesh stage 5: join the fitted submeshes into one watertight mesh.">Joins neighbouring submeshes with the input's topology, relaxes the result on the input surface, reproduces sharp creases and repairs the last bad triangles.</Documentation>
      <InputProperty name="Submeshes" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The fitted submeshes (output of SR Subdivision Fit).</Documentation>
      </InputProperty>
      <InputProperty name="Patches" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The patch layout (output of SR Patch Builder).</Documentation>
      </InputProperty>
      <InputProperty name="Surface" command="SetInputConnection" port_index="2">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The segmented mesh (output of SR Segmentation).</Documentation>
      </InputProperty>
      <IntVectorProperty name="StitchMode" command="SetStitchMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Merge mid-curve"/>
          <Entry value="1" text="Paper strips"/>
        </EnumerationDomain>
        <Documentation>How neighbouring submeshes are joined.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ProjectOntoSurface" command="SetProjectOntoSurface" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Project every vertex onto the input surface before relaxing.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RelaxationIterations" command="SetRelaxationIterations" number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>Sweeps of tangential relaxation (0: none).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="RelaxationStep" command="SetRelaxationStep" number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0.01" max="1"/>
        <Documentation>Fraction of the way to the tangential target moved per sweep.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SnapThreshold" command="SetSnapThreshold" number_of_elements="1" default_values="0.008">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Input points farther than this fraction of the diagonal from the result pull the nearest suitable vertex onto themselves; 0 disables.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SnapMinAngle" command="SetSnapMinAngle" number_of_elements="1" default_values="15">
        <DoubleRangeDomain name="range" min="0" max="60"/>
        <Documentation>Smallest angle (degrees) a snapped vertex's triangles must keep.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NormalFitRounds" command="SetNormalFitRounds" number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="0" max="100"/>
        <Documentation>Rounds of the fit along the normals, before the snap and at the end of both finishes; 0 disables it.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BadRegionRounds" command="SetBadRegionRounds" number_of_elements="1" default_values="6">
        <IntRangeDomain name="range" min="0" max="100"/>
        <Documentation>Rounds of the local remeshing around the triangles still under 30 degrees after the flips (splits, collapses, valence flips, relaxation; the whole mesh when over a fifth of the triangles touch a bad one; the boundary too, along the input's rim; an edit is refused where an input point would get farther away than half an edge); 0 disables it.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RepairBadTriangles" command="SetRepairBadTriangles" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Flip the edges of badly shaped triangles and repair the last ones by vertex moves.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PreserveFeatures" command="SetPreserveFeatures" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Put output edge chains onto the input's feature lines.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FeatureAngle" command="SetFeatureAngle" number_of_elements="1" default_values="45">
        <DoubleRangeDomain name="range" min="1" max="179"/>
        <Documentation>Dihedral angle (degrees) above which an input edge is a feature.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CheckInvariants" command="SetCheckInvariants" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Check the mesh invariants after every stitching pass (field array InvariantChecks).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ReportPasses" command="SetReportPasses" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Add the passes run to the field data (StitchPassNames, StitchPassCounts).</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="SRMesh"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="SRMeshQuality" class="vtkSRMeshQuality" label="SR Mesh Quality">
      <Documentation short_help="srmesh stage 6: triangle quality, regularity and (with a reference) Hausdorff and RMS distance." long_help="srmesh stage 6: triangle quality, regularity and (with a reference) Hausdorff and RMS distance.">Adds cell arrays Quality ((6/sqrt 3) inradius / longest edge) and MinAngle; every statistic (Qmin, Qavg, angles, regularity, topology, distances) is field data.</Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The mesh to measure.</Documentation>
      </InputProperty>
      <InputProperty name="Reference" command="SetInputConnection" port_index="1" null_on_empty="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>Optional reference surface for the two-sided Hausdorff and RMS distances.</Documentation>
        <Hints><Optional/></Hints>
      </InputProperty>
      <DoubleVectorProperty name="DegenerateTolerance" command="SetDegenerateTolerance" number_of_elements="1" default_values="1e-12" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>A triangle is degenerate when twice its area is at most this times the squared diagonal.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfSamples" command="SetNumberOfSamples" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="100000000"/>
        <Documentation>Area-weighted samples per surface for the distances; 0: automatic.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256"/>
        <Documentation>Worker threads of the distance computation; 0: all hardware threads.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="SRMesh"/>
      </Hints>
    </SourceProxy>

  </ProxyGroup>
</ServerManagerConfiguration>
