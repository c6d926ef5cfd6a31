#include "naobox/planner/primitive_distance.h"

#include <algorithm>
#include <cmath>

namespace naobox::planner {
namespace {

using robots::ShapeType;

// Half the width of a primitive's projection on unit direction n (its
// support function about the centre).
double Extent(const WorldPrimitive& s, const Eigen::Vector3d& n) {
  switch (s.type) {
    case ShapeType::kSphere: return s.radius_m;
    case ShapeType::kBox:
      return s.half_extents_m.x() * std::abs(n.dot(s.R_WS.col(0))) +
             s.half_extents_m.y() * std::abs(n.dot(s.R_WS.col(1))) +
             s.half_extents_m.z() * std::abs(n.dot(s.R_WS.col(2)));
    case ShapeType::kCylinder: {
      const double c = std::abs(n.dot(s.R_WS.col(2)));
      return s.half_extents_m.z() * c + s.radius_m * std::sqrt(std::max(0.0, 1.0 - c * c));
    }
  }
  return 0.0;
}

// The gap between the projections of a and b on direction n (any length; 0
// is skipped): a lower bound on their distance, since projection onto a unit
// vector never lengthens a segment (the separating-axis bound, Ericson 5.2.1).
void GapAlong(const WorldPrimitive& a, const WorldPrimitive& b, Eigen::Vector3d n, double* best) {
  const double n2 = n.squaredNorm();
  if (n2 < 1e-20) return;
  n /= std::sqrt(n2);
  const double gap = std::abs(n.dot(b.center_W - a.center_W)) - Extent(a, n) - Extent(b, n);
  *best = std::max(*best, gap);
}

// The axis segment of a cylinder.
void AxisEnds(const WorldPrimitive& c, Eigen::Vector3d* p, Eigen::Vector3d* q) {
  const Eigen::Vector3d h = c.half_extents_m.z() * c.R_WS.col(2);
  *p = c.center_W - h;
  *q = c.center_W + h;
}

// Closest point of primitive s to p (p itself inside).
Eigen::Vector3d ClosestPointOn(const Eigen::Vector3d& p, const WorldPrimitive& s) {
  switch (s.type) {
    case ShapeType::kBox: return ClosestPointOnBox(p, s);
    case ShapeType::kCylinder: return ClosestPointOnCylinder(p, s);
    case ShapeType::kSphere: {
      const Eigen::Vector3d d = p - s.center_W;
      const double n = d.norm();
      return n <= s.radius_m ? p : Eigen::Vector3d(s.center_W + d * (s.radius_m / n));
    }
  }
  return p;
}

// How deep p lies inside a box or cylinder (> 0 inside), and the outward
// normal of the nearest face.
double Depth(const Eigen::Vector3d& p, const WorldPrimitive& s, Eigen::Vector3d* normal) {
  const Eigen::Vector3d d = s.R_WS.transpose() * (p - s.center_W);
  if (s.type == ShapeType::kBox) {
    double depth = INFINITY;
    for (int i = 0; i < 3; ++i) {
      const double to_face = s.half_extents_m[i] - std::abs(d[i]);
      if (to_face < depth) {
        depth = to_face;
        *normal = s.R_WS.col(i) * (d[i] < 0.0 ? -1.0 : 1.0);
      }
    }
    return depth;
  }
  const double axial = s.half_extents_m.z() - std::abs(d.z());
  const double rho = std::hypot(d.x(), d.y());
  const double radial = s.radius_m - rho;
  if (axial < radial || rho == 0.0) {
    *normal = s.R_WS.col(2) * (d.z() < 0.0 ? -1.0 : 1.0);
    return axial;
  }
  *normal = s.R_WS * Eigen::Vector3d(d.x() / rho, d.y() / rho, 0.0);
  return radial;
}

// The separating-axis gaps of two boxes over the face normals of each and
// the cross products of their edge directions (Ericson 4.4.1), worked out in
// a's frame: the same 15 axes as GapAlong's, at a quarter of the cost.
double BoxBoxGap(const WorldPrimitive& a, const WorldPrimitive& b, double enough_m) {
  const Eigen::Matrix3d R = a.R_WS.transpose() * b.R_WS;  // R(i, j) = a_i . b_j
  const Eigen::Matrix3d abs_R = R.cwiseAbs();
  const Eigen::Vector3d t = a.R_WS.transpose() * (b.center_W - a.center_W);
  const Eigen::Vector3d& ha = a.half_extents_m;
  const Eigen::Vector3d& hb = b.half_extents_m;
  double best = -INFINITY;
  for (int i = 0; i < 3; ++i) best = std::max(best, std::abs(t[i]) - ha[i] - abs_R.row(i).dot(hb));
  for (int j = 0; j < 3; ++j) best = std::max(best, std::abs(R.col(j).dot(t)) - hb[j] - abs_R.col(j).dot(ha));
  if (best > enough_m) return best;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      // a_i x b_j in a's frame, from R's entries (no cancellation when the
      // edges are near parallel; those axes are skipped, as GapAlong does).
      const Eigen::Vector3d n = Eigen::Vector3d::Unit(i).cross(R.col(j));
      const double length = n.norm();
      if (length < 1e-10) continue;
      const double extent_a = ha.dot(n.cwiseAbs());
      const double extent_b = hb.dot((R.transpose() * n).cwiseAbs());
      best = std::max(best, (std::abs(n.dot(t)) - extent_a - extent_b) / length);
    }
  }
  return best;
}

// The same for a box and a cylinder: the box's face normals, the cylinder's
// axis and their cross products, in the box's frame.
double BoxCylinderGap(const WorldPrimitive& box, const WorldPrimitive& cyl) {
  const Eigen::Vector3d z = box.R_WS.transpose() * cyl.R_WS.col(2);
  const Eigen::Vector3d t = box.R_WS.transpose() * (cyl.center_W - box.center_W);
  const Eigen::Vector3d& h = box.half_extents_m;
  const double hc = cyl.half_extents_m.z(), r = cyl.radius_m;
  const auto cylinder_extent = [&](double c) { return hc * std::abs(c) + r * std::sqrt(std::max(0.0, 1.0 - c * c)); };
  double best = -INFINITY;
  for (int i = 0; i < 3; ++i) best = std::max(best, std::abs(t[i]) - h[i] - cylinder_extent(z[i]));
  best = std::max(best, std::abs(z.dot(t)) - h.dot(z.cwiseAbs()) - hc);
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d n = Eigen::Vector3d::Unit(i).cross(z);
    const double length = n.norm();
    if (length < 1e-10) continue;
    // n is perpendicular to the cylinder's axis: its extent is its radius.
    best = std::max(best, (std::abs(n.dot(t)) - h.dot(n.cwiseAbs())) / length - r);
  }
  return best;
}

}  // namespace

WorldPrimitive WorldPrimitive::Place(const robots::Shape& shape, const Eigen::Isometry3d& X_WS) {
  WorldPrimitive out;
  out.type = shape.type;
  out.center_W = X_WS.translation();
  out.R_WS = X_WS.linear();
  switch (shape.type) {
    case ShapeType::kSphere:
      out.radius_m = shape.radius_m;
      out.half_extents_m.setConstant(shape.radius_m);
      out.bounding_radius_m = shape.radius_m;
      break;
    case ShapeType::kBox:
      out.half_extents_m = 0.5 * shape.box_size_m;
      out.bounding_radius_m = out.half_extents_m.norm();
      break;
    case ShapeType::kCylinder:
      out.radius_m = shape.radius_m;
      out.half_extents_m = Eigen::Vector3d(shape.radius_m, shape.radius_m, 0.5 * shape.length_m);
      out.bounding_radius_m = std::hypot(shape.radius_m, 0.5 * shape.length_m);
      break;
  }
  return out;
}

Eigen::Vector3d ClosestPointOnSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                      const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double length2 = ab.squaredNorm();
  if (length2 <= 0.0) return a;
  return a + std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) * ab;
}

ClosestPoints SegmentSegment(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1,
                             const Eigen::Vector3d& p2, const Eigen::Vector3d& q2) {
  constexpr double kTiny = 1e-18;  // m^2: a segment this short is a point
  const Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0.0, t = 0.0;
  if (a <= kTiny && e <= kTiny) {
  } else if (a <= kTiny) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= kTiny) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2);
      const double denom = a * e - b * b;
      s = denom > 0.0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  ClosestPoints out;
  out.on_a_W = p1 + s * d1;
  out.on_b_W = p2 + t * d2;
  const Eigen::Vector3d ab = out.on_b_W - out.on_a_W;
  out.distance_m = ab.norm();
  if (out.distance_m > 0.0) out.normal_W = ab / out.distance_m;
  return out;
}

Eigen::Vector3d ClosestPointOnBox(const Eigen::Vector3d& p, const WorldPrimitive& box) {
  const Eigen::Vector3d d = p - box.center_W;
  Eigen::Vector3d q = box.center_W;
  for (int i = 0; i < 3; ++i) {
    const double h = box.half_extents_m[i];
    q += std::clamp(d.dot(box.R_WS.col(i)), -h, h) * box.R_WS.col(i);
  }
  return q;
}

Eigen::Vector3d ClosestPointOnCylinder(const Eigen::Vector3d& p, const WorldPrimitive& cylinder) {
  const Eigen::Vector3d axis = cylinder.R_WS.col(2);
  const Eigen::Vector3d d = p - cylinder.center_W;
  const double z = d.dot(axis);
  Eigen::Vector3d radial = d - z * axis;
  const double rho = radial.norm();
  if (rho > cylinder.radius_m) radial *= cylinder.radius_m / rho;
  const double h = cylinder.half_extents_m.z();
  return cylinder.center_W + std::clamp(z, -h, h) * axis + radial;
}

ClosestPoints SphereDistance(const WorldPrimitive& a, const WorldPrimitive& b) {
  ClosestPoints out;
  const Eigen::Vector3d& c = a.center_W;
  Eigen::Vector3d n;
  double centre_distance = 0.0;  // from c to b's surface, negative inside
  if (b.type == ShapeType::kSphere) {
    const Eigen::Vector3d d = b.center_W - c;
    const double len = d.norm();
    centre_distance = len - b.radius_m;
    n = len > 0.0 ? Eigen::Vector3d(d / len) : Eigen::Vector3d::Zero();
    out.on_b_W = b.center_W - b.radius_m * n;
  } else {
    const Eigen::Vector3d q = ClosestPointOn(c, b);
    const Eigen::Vector3d d = q - c;
    const double len = d.norm();
    if (len > 0.0) {
      centre_distance = len;
      n = d / len;
      out.on_b_W = q;
    } else {
      Eigen::Vector3d outward = Eigen::Vector3d::Zero();
      centre_distance = -Depth(c, b, &outward);
      n = -outward;  // from a into b: a leaves b along -n
      out.on_b_W = c - centre_distance * outward;
    }
  }
  out.distance_m = centre_distance - a.radius_m;
  out.normal_W = n;
  out.on_a_W = c + a.radius_m * n;
  return out;
}

double DistanceLowerBound(const WorldPrimitive& a, const WorldPrimitive& b, double enough_m) {
  if (a.type == ShapeType::kSphere) return SphereDistance(a, b).distance_m;
  if (b.type == ShapeType::kSphere) return SphereDistance(b, a).distance_m;
  // The bound is the largest of the gaps below: once one passes enough_m,
  // the rest cannot bring it back under.
  double best = -INFINITY;
  GapAlong(a, b, b.center_W - a.center_W, &best);
  if (best > enough_m) return best;
  // Face normals and edge directions of each, and the cross products of the
  // edge directions: the 15 axes of the box-box test (Ericson 4.4.1), with a
  // cylinder's axis standing in for a box's three.
  if (a.type == ShapeType::kBox && b.type == ShapeType::kBox) return std::max(best, BoxBoxGap(a, b, enough_m));
  if (a.type == ShapeType::kBox) {
    best = std::max(best, BoxCylinderGap(a, b));
  } else if (b.type == ShapeType::kBox) {
    best = std::max(best, BoxCylinderGap(b, a));
  }
  if (best > enough_m) return best;
  // Two cylinders: their axes and its cross product (a box's pairs are done above).
  const bool cylinders = a.type == ShapeType::kCylinder && b.type == ShapeType::kCylinder;
  const int na = cylinders ? 1 : 0;
  const int nb = cylinders ? 1 : 0;
  const auto axis = [](const WorldPrimitive& s, int i) -> Eigen::Vector3d {
    return s.type == ShapeType::kBox ? s.R_WS.col(i) : s.R_WS.col(2);
  };
  for (int i = 0; i < na; ++i) GapAlong(a, b, axis(a, i), &best);
  for (int j = 0; j < nb; ++j) GapAlong(a, b, axis(b, j), &best);
  for (int i = 0; i < na; ++i) {
    for (int j = 0; j < nb; ++j) GapAlong(a, b, axis(a, i).cross(axis(b, j)), &best);
  }
  // A cylinder's curved side: the direction between the closest points of its
  // axis and the other shape (exact for side-to-side contact).
  if (a.type == ShapeType::kCylinder || b.type == ShapeType::kCylinder) {
    const bool swap = a.type != ShapeType::kCylinder;
    const WorldPrimitive& cyl = swap ? b : a;
    const WorldPrimitive& other = swap ? a : b;
    Eigen::Vector3d p, q;
    AxisEnds(cyl, &p, &q);
    Eigen::Vector3d on_axis, on_other;
    if (other.type == ShapeType::kCylinder) {
      Eigen::Vector3d p2, q2;
      AxisEnds(other, &p2, &q2);
      const ClosestPoints c = SegmentSegment(p, q, p2, q2);
      on_axis = c.on_a_W;
      on_other = c.on_b_W;
    } else {
      // Alternating projections between the axis and the box converge to
      // their closest points (both are convex); three rounds are plenty for
      // a direction.
      on_axis = ClosestPointOnSegment(other.center_W, p, q);
      for (int k = 0; k < 3; ++k) {
        on_other = ClosestPointOnBox(on_axis, other);
        on_axis = ClosestPointOnSegment(on_other, p, q);
      }
    }
    GapAlong(a, b, on_other - on_axis, &best);
  }
  return best;
}

}  // namespace naobox::planner
