"""srmesh: curvature-adapted semi-regular remeshing as VTK filters.

Every filter of the SRMesh::Filters module is importable from here, e.g.
``from srmesh import vtkSRCurvature``.
"""
import vtkmodules.vtkCommonCore  # noqa: F401  (load VTK's own modules first)
import vtkmodules.vtkCommonDataModel  # noqa: F401
import vtkmodules.vtkCommonExecutionModel  # noqa: F401

from .SRMeshFilters import *  # noqa: F401,F403
