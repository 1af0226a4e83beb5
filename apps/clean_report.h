// The lines the cleaning stage prints on stderr ("clean: welded 12 vertices", ...), shared by
// `srmesh clean` and every command that cleans its input first.
#pragma once

#include <iosfwd>

class vtkSRClean;

namespace srmesh
{
struct CleanResult;

namespace cli
{

/// Writes one "clean: ..." line per action vtkSRClean took in its last Update() (actions with a
/// zero count are not printed; "clean: nothing to fix" when there were none), then the
/// components and the output size. Dropped components are reported as "clean: warning: ...".
void print_clean_report(vtkSRClean* clean, std::ostream& os);
/// The same for the cleaning of a remesh run (`min_component_faces` as CleanOptions).
void print_clean_report(const CleanResult& clean, int min_component_faces, std::ostream& os);

} // namespace cli
} // namespace srmesh
