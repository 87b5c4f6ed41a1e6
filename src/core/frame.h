// Frame: an affine frame in 3D (paper Appendix B), used for Frame2/Frame2d and Frame3 alike.
// Columns are the local axes in parent coordinates: right (x), heading (y), up (z), and the
// origin (position). The identity frame has heading (0,1,0) and up (0,0,1). Column lengths are
// the frame's size. Local operations (translate, advance, rotate*) compose on the right,
// M' = M * op; rotateDeg(angle, point[, axis]) rotates in parent coordinates. Angles are degrees.
// Deco's rotation sign (turn, rotateDeg, rotateYaw, RenderAPI.rotate, the symmetry groups'
// angles), as in Flash's Deco: a positive angle turns clockwise seen from the tip of the axis
// looking back at the origin, the left-hand rule. About z with y up, the heading (0, 1) turns to
// (sin a, cos a), from +y towards +x: rotateDeg(atan2(d.x, d.y) in degrees) heads along d.
// rotatePitch and rotateRoll keep the right-hand rule, so that with yaw they are the aviation
// turns: yaw to the right, pitch the heading up towards up, roll the right axis down. The JS
// prelude (src/script/js/frame.js) is this class's twin.
#pragma once

#include "core/vector.h"

namespace deco {

struct Frame {
  Vector3 right{1, 0, 0};
  Vector3 heading{0, 1, 0};
  Vector3 up{0, 0, 1};
  Vector3 position{0, 0, 0};

  static Frame identity() { return {}; }
  static Frame translation(Vector3 t);
  static Frame scaling(Vector3 s);
  // Rotation about an axis through the origin (axis need not be unit length), by the right-hand
  // rule (counter-clockwise seen from the axis's tip).
  static Frame rotation(double degrees, Vector3 axis);
  // Deco's rotation about an axis through the origin: rotation(-degrees, axis), clockwise seen
  // from the axis's tip; turn(90) takes the heading (0, 1) to (1, 0).
  static Frame turn(double degrees, Vector3 axis = {0, 0, 1}) { return rotation(-degrees, axis); }

  Vector3 applyToPoint(Vector3 p) const { return right * p.x + heading * p.y + up * p.z + position; }
  Vector3 applyToVector(Vector3 v) const { return right * v.x + heading * v.y + up * v.z; }
  // Parent coordinates → frame coordinates; a singular frame maps everything to the origin.
  Vector3 toLocalCoords(Vector3 p) const;
  double determinant() const { return right.dot(heading.cross(up)); }
  Frame inverse() const;
  Vector3 size() const { return {right.length(), heading.length(), up.length()}; }
  // Uniform scale factor of the xy plane (sqrt of the 2D determinant's magnitude).
  double planarScale() const;

  Frame operator*(const Frame& o) const;  // matrix product: apply o, then this
  bool operator==(const Frame&) const = default;

  void translate(Vector3 local) { position = applyToPoint(local); }
  void advance(double distance) { position = position + heading * distance; }
  void setPosition(Vector3 p) { position = p; }
  // setHeading/setUp/setRight turn the frame so that axis points along the (non-zero) direction,
  // keeping the sizes and giving a right-handed basis; a zero direction leaves the frame as is.
  void setHeading(Vector3 h);
  void setUp(Vector3 u);
  void setRight(Vector3 r);
  void setSize(Vector3 s);
  // Turns about the local z axis by Deco's sign (turn); with a point, about the line through
  // that point along axis (default z) in parent coordinates, by the same sign for any axis, so
  // rotateDeg(a, point) and rotateDeg(a, point, {0, 0, 1}) agree with rotateDeg(a) about z.
  void rotateDeg(double degrees) { *this = *this * turn(degrees); }
  void rotateDeg(double degrees, Vector3 point, Vector3 axis = {0, 0, 1});
  void rotatePitch(double degrees) { *this = *this * rotation(degrees, {1, 0, 0}); }
  void rotateYaw(double degrees) { rotateDeg(degrees); }
  void rotateRoll(double degrees) { *this = *this * rotation(degrees, {0, 1, 0}); }
  // Turns the heading towards `point` by at most maxDegrees (its magnitude), rotating the frame
  // in parent coordinates about its position: about the axis heading x (point - position), the
  // shortest way; a point straight behind turns it about its up axis. When the heading and the
  // direction to the point both have z = 0 (the paper's plane case), about the parent's z axis.
  void rotateTowards(Vector3 point, double maxDegrees);
  // heading += v in the xy plane, keeping the heading's length; right follows, up stays.
  void addToHeading(Vector2 v);
};

}  // namespace deco
