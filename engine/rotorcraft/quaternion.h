#pragma once
// Unit quaternions for attitude, templated on the scalar. q = (w, x, y, z) rotates vectors from B to
// W: v_W = R(q) v_B. Euler angles are the aerospace 3-2-1 set (Padfield: roll phi right wing down
// positive, pitch theta nose up positive, yaw psi nose right positive).
#include <cmath>

#include "engine/core/vec3.h"
#include "engine/frames/rotation.h"
#include "engine/core/vector_math.h"

namespace deckwake::rotorcraft {

template <typename T>
frames::Rotation<T> RotationFromQuaternion(const T* q) {
  const T n = math::Sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  const T w = q[0] / n, x = q[1] / n, y = q[2] / n, z = q[3] / n;
  return {{{T(1) - T(2) * (y * y + z * z), T(2) * (x * y - w * z), T(2) * (x * z + w * y)},
           {T(2) * (x * y + w * z), T(1) - T(2) * (x * x + z * z), T(2) * (y * z - w * x)},
           {T(2) * (x * z - w * y), T(2) * (y * z + w * x), T(1) - T(2) * (x * x + y * y)}}};
}

/// q for 3-2-1 Euler angles (phi, theta, psi).
template <typename T>
void QuaternionFromEuler321(const T& phi, const T& theta, const T& psi, T* q) {
  const T cf = math::Cos(phi / T(2)), sf = math::Sin(phi / T(2)), ct = math::Cos(theta / T(2)), st = math::Sin(theta / T(2)),
          cp = math::Cos(psi / T(2)), sp = math::Sin(psi / T(2));
  q[0] = cf * ct * cp + sf * st * sp;
  q[1] = sf * ct * cp - cf * st * sp;
  q[2] = cf * st * cp + sf * ct * sp;
  q[3] = cf * ct * sp - sf * st * cp;
}

/// Euler angles (phi, theta, psi) of q.
template <typename T>
Vec3<T> Euler321FromQuaternion(const T* q) {
  const frames::Rotation<T> R = RotationFromQuaternion(q);
  return {math::Atan2(R.m[2][1], R.m[2][2]), math::Asin(-R.m[2][0]), math::Atan2(R.m[1][0], R.m[0][0])};
}

/// dq/dt for body rates w_B: q_dot = 1/2 q (x) (0, w_B).
template <typename T>
void QuaternionRate(const T* q, const Vec3<T>& w, T* q_dot) {
  q_dot[0] = T(-0.5) * (q[1] * w.x + q[2] * w.y + q[3] * w.z);
  q_dot[1] = T(0.5) * (q[0] * w.x + q[2] * w.z - q[3] * w.y);
  q_dot[2] = T(0.5) * (q[0] * w.y + q[3] * w.x - q[1] * w.z);
  q_dot[3] = T(0.5) * (q[0] * w.z + q[1] * w.y - q[2] * w.x);
}

template <typename T>
Vec3<T> Cross(const Vec3<T>& a, const Vec3<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

}  // namespace deckwake::rotorcraft
