// Exhaustive and branch-and-bound search of the CSM lattice (Olson 2009; Cartographer's fast
// correlative matcher). Both return the same optimum, ties broken towards the smallest
// candidate index, because candidates are compared by one packed key. The score less the
// motion prior's penalty is maximized; a node's bound adds the prior's maximum over its box
// (the penalty is separable and grows with |offset|, so that is its value at the box point
// nearest the guess), which keeps the search exact.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "csm_lattice.hpp"
#include "likelihood_grid.hpp"

namespace spanbench::localizer {

struct LatticeBest {
    std::uint64_t key = 0;   ///< the winner's packed (prior-weighted score, index)
    std::int64_t nodes = 0;  ///< grid sums evaluated
};

/// The best candidate of the lattice for the scan (search points, sensor frame) around
/// T_guess; one parallel task per yaw.
LatticeBest SearchLattice(const LikelihoodGrid& g, const Lattice& L,
                          const std::vector<Eigen::Vector3f>& scan,
                          const Eigen::Isometry3d& T_guess, bool branch_and_bound);

}  // namespace spanbench::localizer
