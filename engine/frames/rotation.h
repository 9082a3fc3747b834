#pragma once
// Rotations between the frames of DESIGN.md. R_AB takes a vector expressed in B to A:
// v_A = R_AB * v_B. Euler angles are the aerospace 3-2-1 sequence (yaw psi, pitch theta, roll phi).
#include <cmath>

#include "engine/core/vec3.h"
#include "engine/core/vector_math.h"

namespace deckwake::frames {

template <typename T>
struct Rotation {
  T m[3][3];  ///< row-major

  static constexpr Rotation Identity() { return {{{T(1), T(0), T(0)}, {T(0), T(1), T(0)}, {T(0), T(0), T(1)}}}; }

  constexpr Vec3<T> operator*(const Vec3<T>& v) const {
    return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z, m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
            m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
  }
  constexpr Rotation Transpose() const {
    Rotation t{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) t.m[i][j] = m[j][i];
    return t;
  }
  friend constexpr Rotation operator*(const Rotation& a, const Rotation& b) {
    Rotation c{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) c.m[i][j] = a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j] + a.m[i][2] * b.m[2][j];
    return c;
  }
};

/// R_AB for B obtained from A by yaw psi about z, then pitch theta about y', then roll phi about x''
/// (3-2-1 Euler angles, radians). With A = W (NED) and B = S this is the ship's attitude: phi > 0 is
/// starboard down, theta > 0 bow up, psi the heading.
template <typename T>
Rotation<T> RotationFromEuler321(const T& phi, const T& theta, const T& psi) {
  const T cf = math::Cos(phi), sf = math::Sin(phi), ct = math::Cos(theta), st = math::Sin(theta), cp = math::Cos(psi), sp = math::Sin(psi);
  return {{{ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp},
           {ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp},
           {-st, sf * ct, cf * ct}}};
}

}  // namespace deckwake::frames
