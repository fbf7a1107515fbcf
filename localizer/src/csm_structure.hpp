// Local structure of the CSM reference: which points lie on a line (wires) or a plane, as
// residual projectors for the refinement, and lines drawn out for the likelihood grid.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace spanbench::localizer {

/// Per reference point, the residual projector from the principal axes of its neighbours within
/// radius_m: I - u u^T on a line (u its direction), n n^T on a plane, else I. Empty if radius 0.
std::vector<Eigen::Matrix3f> StructureProjectors(const std::vector<Eigen::Vector3f>& pts,
                                                 double radius_m);

/// The points plus, for each point on a line (projector I - u u^T), samples every step_m along
/// the line out to half_length_m on both sides.
std::vector<Eigen::Vector3f> DrawAlongLines(const std::vector<Eigen::Vector3f>& pts,
                                            const std::vector<Eigen::Matrix3f>& projectors,
                                            float half_length_m, float step_m);

}  // namespace spanbench::localizer
