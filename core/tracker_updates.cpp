// SPDX-License-Identifier: GPL-3.0-or-later
#include "tracker_updates.h"

#include <cmath>

#include <Eigen/Cholesky>

namespace starcal {

Mat3 installationRightJacobian(const Vec3& a) {
  // C_m_s = Rz(az) Rx(ax) Ry(ay). d/day: C [e_y x]; d/dax: Rz Rx [e_x x] Ry = C [(Ry^T e_x) x];
  // d/daz: Rz [e_z x] Rx Ry = C [((Rx Ry)^T e_z) x].
  const Mat3 Rx = rotX(a.x()), Ry = rotY(a.y());
  Mat3 G;
  G.col(0) = Ry.transpose() * Vec3::UnitX();
  G.col(1) = Vec3::UnitY();
  G.col(2) = (Rx * Ry).transpose() * Vec3::UnitZ();
  return G;
}

void attitudeModel(const Mat3& C_n_s, const Mat3& C_n_m, const Vec3& alpha, const Vec3& dtheta, Vec3& z,
                   Eigen::Matrix<double, 3, kNumStates>& H) {
  // Truth: C_n_m = Rot(phi) C_p_m, C_m_s(alpha + d) = C_m_s(alpha) Exp(G d), so
  //   C_s_n(true) = Exp(-G d) C_s_m Rot(dtheta) C_m_p Rot(-phi) = Exp(-G d - C_s_n_hat phi) C_s_n_hat,
  // and z = log(C_s_n(meas) C_s_n_hat^T) = -C_s_n_hat phi - G d + noise.
  const Mat3 C_s_m = installationDcm(alpha).transpose();
  const Mat3 C_s_n_hat = C_s_m * rotvecToDcm(dtheta) * C_n_m.transpose();
  z = dcmToRotvec(C_n_s.transpose() * C_s_n_hat.transpose());
  H.setZero();
  H.block<3, 3>(0, kPhi) = -C_s_n_hat;
  H.block<3, 3>(0, kAlpha) = -installationRightJacobian(alpha);
}

Vec3 delayedStar(const Vec3& r_n, const Mat3& C_n_m, const Vec3& alpha, const Vec3& w, double d, Vec3* dr_dd) {
  const Mat3 C_s_m = installationDcm(alpha).transpose();
  const Vec3 u = rotvecToDcm(w * d) * (C_n_m.transpose() * r_n);
  if (dr_dd) *dr_dd = C_s_m * w.cross(u);
  return C_s_m * u;
}

template <int M>
UpdateInfo augmentedUpdate(CalibrationFilter& f, TimeOffsetState* d, const AugModel<M>& model,
                           const Eigen::Matrix<double, M, M>& R, double gate, int maxIter) {
  constexpr int N = kNumStates + 1;
  using VecN = Eigen::Matrix<double, N, 1>;
  using MatN = Eigen::Matrix<double, N, N>;
  using MatMN = Eigen::Matrix<double, M, N>;
  using MatNM = Eigen::Matrix<double, N, M>;
  UpdateInfo info;
  info.dof = M;
  VecN x0 = VecN::Zero();
  MatN P0 = MatN::Zero();
  x0.template head<kNumStates>() = f.x();
  P0.template topLeftCorner<kNumStates, kNumStates>() = f.P();
  if (d) {
    x0[kNumStates] = d->x;
    P0.template topRightCorner<kNumStates, 1>() = d->cross;
    P0.template bottomLeftCorner<1, kNumStates>() = d->cross.transpose();
    P0(kNumStates, kNumStates) = d->var;
  }
  VecN xi = x0;
  Eigen::Matrix<double, M, 1> y;
  Eigen::Matrix<double, M, 1> nuLast = Eigen::Matrix<double, M, 1>::Zero();  // the innovation of the last step
  MatMN H;
  model(xi, y, H);
  if (!d) H.col(kNumStates).setZero();
  for (int it = 0; it < std::max(1, maxIter); ++it) {
    const MatMN HP = H * P0;
    const Eigen::Matrix<double, M, M> S = HP * H.transpose() + R;
    const Eigen::LLT<Eigen::Matrix<double, M, M>> llt(S);
    if (llt.info() != Eigen::Success) return info;
    const Eigen::Matrix<double, M, 1> nu = y - H * (x0 - xi);
    if (it == 0) {
      info.nis = nu.dot(llt.solve(nu));
      static_assert(M <= 3, "UpdateInfo keeps three innovation components");
      info.innovation.template head<M>() = nu;
      if (gate > 0.0 && !(info.nis <= gate)) return info;
    }
    const MatNM K = llt.solve(HP).transpose();
    const VecN xn = x0 + K * nu;
    nuLast = nu;
    const VecN dx = xn - xi;
    const double step = std::max(dx.template segment<3>(kPhi).cwiseAbs().maxCoeff(),
                                 dx.template segment<3>(kAlpha).cwiseAbs().maxCoeff());
    xi = xn;
    if (it + 1 >= maxIter || step < 1e-9) break;
    model(xi, y, H);
    if (!d) H.col(kNumStates).setZero();
  }
  // Covariance with the final linearisation (Joseph form).
  const MatMN HP = H * P0;
  const Eigen::Matrix<double, M, M> S = HP * H.transpose() + R;
  const Eigen::LLT<Eigen::Matrix<double, M, M>> llt(S);
  if (llt.info() != Eigen::Success) return info;
  const MatNM K = llt.solve(HP).transpose();
  const MatN A = P0 - K * HP;
  MatN P = A - (A * H.transpose()) * K.transpose() + K * R * K.transpose();
  P = 0.5 * (P + P.transpose()).eval();
  const StateMat P15 = f.P();  // the 15-state P0, before setState
  f.setState(xi.template head<kNumStates>(), P.template topLeftCorner<kNumStates, kNumStates>());
  if (!d && f.extras() > 0) {
    // The IMU model's states (never together with the time offset: CalibrationEngine refuses it).
    // H has no column for them, so their part is the filter's own updateExtras with this update's
    // last linearisation and innovation, as the iterated star update does it.
    const Eigen::Matrix<double, M, kNumStates> H15 = H.template leftCols<kNumStates>();
    const Eigen::Matrix<double, M, kNumStates> HP15 = H15 * P15;
    const Eigen::Matrix<double, M, M> Si = llt.solve(Eigen::Matrix<double, M, M>::Identity());
    const Eigen::Matrix<double, kNumStates, M> K15 = K.template topRows<kNumStates>();
    const Eigen::Matrix<double, kNumStates, M> B1 =
        A.template topLeftCorner<kNumStates, kNumStates>() * H15.transpose() - K15 * R;
    f.updateExtras<M>(H15, HP15, Si, R, &nuLast, K15, B1);
  }
  if (d) {
    d->x = xi[kNumStates];
    d->cross = P.template topRightCorner<kNumStates, 1>();
    d->var = P(kNumStates, kNumStates);
  }
  info.accepted = true;
  return info;
}

template UpdateInfo augmentedUpdate<2>(CalibrationFilter&, TimeOffsetState*, const AugModel<2>&, const Eigen::Matrix2d&,
                                       double, int);
template UpdateInfo augmentedUpdate<3>(CalibrationFilter&, TimeOffsetState*, const AugModel<3>&, const Eigen::Matrix3d&,
                                       double, int);

}  // namespace starcal
