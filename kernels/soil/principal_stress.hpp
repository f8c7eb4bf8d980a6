// Principal stresses and directions of a symmetric tensor, device-safe (no allocation, fixed work):
// closed form in the plane (2D: the xy block; zz is already principal), cyclic Jacobi rotations in
// 3D. Needed by the artificial stress of Gray, Monaghan & Swift (2001), which is built in the
// principal frame and rotated back.
#pragma once
#include "core/compat.hpp"
#include "soil/stress.hpp"

namespace geosph {

struct Principal {
  Real value[3];
  Real vec[3][3];  // vec[k] is the unit direction of value[k]
};

// Plane block [[xx, xy], [xy, yy]]: eigenvalues and the rotation angle theta of the first axis.
KOKKOS_INLINE_FUNCTION Principal principal_2d(const SymTensor& s) {
  Principal p;
  const Real c = Real(0.5) * (s.xx + s.yy), d = Real(0.5) * (s.xx - s.yy);
  const Real rad = math::sqrt(d * d + s.xy * s.xy);
  p.value[0] = c + rad;
  p.value[1] = c - rad;
  p.value[2] = s.zz;
  // direction of value[0]: (cos t, sin t) with tan 2t = 2 xy / (xx - yy)
  Real cs = 1, sn = 0;
  if (rad > Real(0)) {
    const Real cos2 = d / rad, sin2 = s.xy / rad;
    cs = math::sqrt(Real(0.5) * (Real(1) + cos2));
    sn = cs > Real(0) ? Real(0.5) * sin2 / cs : Real(1);
  }
  p.vec[0][0] = cs;
  p.vec[0][1] = sn;
  p.vec[0][2] = 0;
  p.vec[1][0] = -sn;
  p.vec[1][1] = cs;
  p.vec[1][2] = 0;
  p.vec[2][0] = 0;
  p.vec[2][1] = 0;
  p.vec[2][2] = 1;
  return p;
}

// 3D: cyclic Jacobi, at most 12 sweeps (quadratic convergence: ~5 suffice in double).
KOKKOS_INLINE_FUNCTION Principal principal_3d(const SymTensor& s) {
  Real a[3][3] = {{s.xx, s.xy, s.xz}, {s.xy, s.yy, s.yz}, {s.xz, s.yz, s.zz}};
  Real v[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const Real scale = math::fabs(a[0][0]) + math::fabs(a[1][1]) + math::fabs(a[2][2]) +
                     math::fabs(a[0][1]) + math::fabs(a[0][2]) + math::fabs(a[1][2]);
  for (int sweep = 0; sweep < 12; ++sweep) {
    const Real off = math::fabs(a[0][1]) + math::fabs(a[0][2]) + math::fabs(a[1][2]);
    if (!(off > Real(1e-15) * scale)) break;  // also stops on an all-zero tensor
    for (int p = 0; p < 2; ++p)
      for (int q = p + 1; q < 3; ++q) {
        if (a[p][q] == Real(0)) continue;
        const Real theta = (a[q][q] - a[p][p]) / (Real(2) * a[p][q]);
        const Real t = (theta >= 0 ? Real(1) : Real(-1)) /
                       (math::fabs(theta) + math::sqrt(theta * theta + Real(1)));
        const Real c = Real(1) / math::sqrt(t * t + Real(1)), sn = t * c;
        for (int k = 0; k < 3; ++k) {  // A <- A J
          const Real akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - sn * akq;
          a[k][q] = sn * akp + c * akq;
        }
        for (int k = 0; k < 3; ++k) {  // A <- J^T A
          const Real apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - sn * aqk;
          a[q][k] = sn * apk + c * aqk;
        }
        for (int k = 0; k < 3; ++k) {  // V <- V J (columns are eigenvectors)
          const Real vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - sn * vkq;
          v[k][q] = sn * vkp + c * vkq;
        }
      }
  }
  Principal out;
  for (int k = 0; k < 3; ++k) {
    out.value[k] = a[k][k];
    for (int d = 0; d < 3; ++d) out.vec[k][d] = v[d][k];
  }
  return out;
}

}  // namespace geosph
