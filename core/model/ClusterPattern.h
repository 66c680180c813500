#pragma once
// Where the copies of a clustered or multiplied part sit beside the rocket's axis, and what N
// copies of one body weigh there. A cluster (OpenRocket's "clusterconfiguration" of an inner
// tube, techdoc 2.3 and its Clusterable interface) is N tubes in a ring or a row, spaced by the
// tube's outer diameter times `scale` (neighbours touch at scale 1), turned by `rotation` about
// the axis; each tube holds its own copy of the motor (sim/FlightSetup.h: MountedMotor).
//
// Loft's convention: a ring's copy k sits at angle rotation + 2 pi k / N from the body's y axis
// (a row's copies along the y axis turned by rotation). OpenRocket's patterns are the same
// shapes, but their copies may start at another angle; only a cluster of unlike motors would see
// the difference, and a cluster holds one motor type.
#include "model/MassProperties.h"

#include <vector>

namespace loft {

// A position across the rocket: body y and z (m) from the rocket's axis.
struct LateralOffset {
    double y_m = 0, z_m = 0;
};

enum class ClusterArrangement { Ring = 0, Row = 1 };

// The N positions of a cluster (N = 1: one on the axis). tubeOuterRadius_m > 0, scale >= 0.
std::vector<LateralOffset> clusterOffsets(int count, ClusterArrangement arrangement, double tubeOuterRadius_m,
                                          double scale, double rotation_rad);

// The offset at distance r and angle a from the body's y axis, with a component under 1e-12 r
// set to exactly zero (cos 90 deg is 6e-17 in floating point), so that copies on opposite sides
// (two pod sets at 0 and 180 deg) cancel exactly.
LateralOffset offsetAt(double r_m, double angle_rad);

// The sum of the offsets, the lever of N equal thrusts: exactly zero when the positions are
// symmetric about the axis (the sum's length under 1e-12 of the summed distances; rounding
// would otherwise leave a moment of 1e-17 N m on a symmetric cluster of like motors).
LateralOffset offsetSum(const std::vector<LateralOffset>& at);

// N copies of `one` (its CG on the axis at one.cg_m, its inertias about its own axis), one at
// each offset, by the parallel-axis theorem: about the roll axis each copy adds m r^2; about a
// transverse axis m times the squared distance from that axis, whose mean over the two
// transverse axes is m r^2 / 2 (each axis's value for a ring of 3 or more). The mass model is
// axially symmetric (MassProperties.h): the CG stays on the axis and the two transverse inertias
// are their mean. Empty `at`: `one` itself.
MassProperties copiesAt(const MassProperties& one, const std::vector<LateralOffset>& at);

} // namespace loft
