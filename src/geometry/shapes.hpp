#pragma once
// Triangle meshes of the simple shapes, so that every primitive can also be a mesh wall (one that
// moves, or one that is compared with its analytic twin), and the transform that places a mesh
// read from a file. Triangles are counter-clockwise about the stated normal.
#include <array>

#include "core/quat.hpp"
#include "geometry/trimesh.hpp"

namespace clod {

/// In-plane unit axes (u, v) of a plane with unit `normal`: u is the x axis projected onto the
/// plane (the y axis when the normal is within 0.1 of x), v = normal x u.
std::array<Vec3, 2> plane_axes(const Vec3& normal);

/// A rectangle of `size` along the unit in-plane axes u and v centred on `center`, split into
/// nu x nv cells of two triangles each, normals along u x v.
TriMesh make_rectangle(const Vec3& center, const std::array<double, 2>& size, const Vec3& u,
                       const Vec3& v, int nu = 1, int nv = 1);
/// The six faces of an axis-aligned box with inward normals (the top left out with open_top),
/// each face split into `divisions` x `divisions` cells; shared edges are welded.
TriMesh make_box(const Vec3& min, const Vec3& max, bool open_top, int divisions = 1);
/// The mantle of a cylinder (no caps), normals towards the axis, `segments` around, `rings`
/// along its length.
TriMesh make_cylinder(const Vec3& center, const Vec3& axis, double radius, double length,
                      int segments = 48, int rings = 1);
/// A disk (a fan of `segments` triangles) with normal `normal`.
TriMesh make_disk(const Vec3& center, const Vec3& normal, double radius, int segments = 48);
/// The mantle of a cone frustum: radius r0 at center - length/2 axis, r1 at center + length/2
/// axis (either may be 0, a tip), normals towards the axis.
TriMesh make_cone(const Vec3& center, const Vec3& axis, double r0, double r1, double length,
                  int segments = 48);

/// Places a mesh: scales about the origin, rotates by rot_deg (degrees about x, then y, then z,
/// fixed axes), then translates.
void transform_mesh(TriMesh& mesh, double scale, const Vec3& rot_deg, const Vec3& translate);
/// The rotation of `transform_mesh` (and of a particle file's `rotate`): rot_deg degrees about the
/// fixed x, then y, then z axes, applied to v.
Vec3 rotate_fixed_axes(const Vec3& v, const Vec3& rot_deg);
/// The same rotation as a unit quaternion (q_z q_y q_x), for orientations.
Quat fixed_axes_rotation(const Vec3& rot_deg);

/// Area-weighted centroid of the surface (m).
Vec3 surface_centroid(const TriMesh& mesh);

}  // namespace clod
