// Separating directions of 3D pairs (2.2.7): the directions along which one part can move away
// from another for ever without the open parts meeting, as the complement of open polyhedral
// cones, one per convex piece of the configuration obstacle, with their boundaries on the unit
// sphere (central projection, [65]) for the arrangement of the single-handed query.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "cspace/pair_space_3d.hpp"

namespace tsep::detail {

// An integer direction with, when every coordinate fits, a 64-bit copy for fast exact signs.
struct Dir3 {
  QPoint3 q;                      // primitive integer vector
  std::array<std::int64_t, 3> i;  // q as int64 when `small`
  bool small = false;             // every |coordinate| < 2^62
  std::array<double, 3> unit;     // q / |q| in doubles, for culling only
};
Dir3 make_dir3(const QPoint3& v);  // made primitive; v must not be zero
Dir3 negate_3d(const Dir3& d);     // -d, without recomputing anything

// A great-circle arc of less than pi from `from` to `to` (integer directions), on the circle
// with normal from x to.
struct SphereArc3 {
  Dir3 from, to, normal;
};

// The open cone {w : n.w > 0 for every n in normals} of directions along which part i, moving
// alone relative to part j, enters the interior of one obstacle piece (for a piece around the
// origin: the interior of its tangent cone there; else of the cone over the piece). Its closure's
// boundary on the sphere as arcs of less than pi (a half-space's circle cut in four, a wedge's
// two half-circles cut in two).
struct BlockingCone3 {
  std::vector<Dir3> normals;  // inward, primitive integer vectors, one per facet of the cone
  std::vector<SphereArc3> arcs;
  // A cap {w : center.w >= cos_radius |w|} (doubles) containing the cone, for culling only
  // (cos_radius -2: none known).
  std::array<double, 3> center{0, 0, 1};
  double cos_radius = -2.0;
  // 0 for a piece touching the origin (a contact), else the distance to its nearest vertex
  // (doubles): closer pieces constrain more, for the order of the branch-and-bound only.
  double distance = 0.0;
};

// The blocking cones of a pair, one per obstacle piece (equal cones once). The pair must not
// overlap (no piece contains the origin in its interior).
std::vector<BlockingCone3> blocking_cones_3d(const PairSpace3& pair);

// Whether moving part i along u (not zero) relative to part j enters the interior of the
// obstacle: the ray {t u : t > 0} meets the interior of some piece (each piece's facets give an
// interval of t, exactly). The same relation as !separates_3d on the pair's cones, without them.
bool ray_enters_obstacle_3d(const PairSpace3& pair, const QPoint3& u);

// Whether the direction u (not zero) lies in the open cone.
bool in_open_cone_3d(const BlockingCone3& cone, const Dir3& u);

// Whether moving part i along u (relative to part j; u not zero) separates the pair: u lies in
// none of the pair's open cones.
bool separates_3d(const std::vector<BlockingCone3>& cones, const Dir3& u);

// The vertices of the arrangement on the sphere formed by the arcs of the given cones and of
// their negations (-C: the directions along which part j leaves part i): every arc end and every
// point where two arcs cross, once each. The blocking relation of the pairs is constant on every
// face of this arrangement and only loses blockers towards a vertex of the face's closure (the
// cones are open), so a single-handed motion exists iff one exists along one of these directions.
// `stop` is asked now and then; when it answers true the result is empty (a limit was hit).
std::vector<Dir3> arrangement_vertices_3d(const std::vector<const BlockingCone3*>& cones,
                                          const std::function<bool()>& stop = {});

}  // namespace tsep::detail
