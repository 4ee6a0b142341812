// SPDX-License-Identifier: GPL-3.0-or-later
#include "filter.h"

#include <cmath>

#include <Eigen/Cholesky>

#include "error.h"

namespace starcal {

namespace {
/// S^-1 of a symmetric positive definite 2x2 S in closed form; false when S is not positive
/// definite. (Eigen's LLT solve of a 2x15 right-hand side goes through its blocked triangular
/// solver, which costs more than the whole update around it.)
inline bool inverse2(const Eigen::Matrix2d& S, Eigen::Matrix2d& Si) {
  const double det = S(0, 0) * S(1, 1) - S(0, 1) * S(1, 0);
  if (!(S(0, 0) > 0.0) || !(det > 0.0)) return false;
  Si << S(1, 1) / det, -S(0, 1) / det, -S(1, 0) / det, S(0, 0) / det;
  return true;
}
/// H P and H P H^T for a star row pair: H (starModel's rows projected) is zero outside its phi
/// and alpha columns, so only those 6 columns enter.
inline Eigen::Matrix<double, 2, kNumStates> starHP(const Eigen::Matrix<double, 2, kNumStates>& H, const StateMat& P) {
  Eigen::Matrix<double, 2, kNumStates> HP = H.middleCols<3>(kPhi).lazyProduct(P.middleRows<3>(kPhi));
  HP.noalias() += H.middleCols<3>(kAlpha).lazyProduct(P.middleRows<3>(kAlpha));
  return HP;
}
template <typename Derived>
inline Eigen::Matrix<double, Derived::RowsAtCompileTime, 2> timesStarHt(const Eigen::MatrixBase<Derived>& A,
                                                                        const Eigen::Matrix<double, 2, kNumStates>& H) {
  Eigen::Matrix<double, Derived::RowsAtCompileTime, 2> B =
      A.template middleCols<3>(kPhi).lazyProduct(H.middleCols<3>(kPhi).transpose());
  B.noalias() += A.template middleCols<3>(kAlpha).lazyProduct(H.middleCols<3>(kAlpha).transpose());
  return B;
}
}  // namespace

CalibrationFilter::CalibrationFilter(const Site& site, const FilterConfig& cfg) : site_(site), cfg_(cfg) {
  P_ = cfg.p0 ? *cfg.p0 : StateMat(cfg.p0Sigma.cwiseProduct(cfg.p0Sigma).asDiagonal());
  w_ie_n_ = earthRateN(site);
  rm_ = radiusMeridian(site.lat) + site.height;
  rn_ = radiusPrimeVertical(site.lat) + site.height;
  tanLat_ = std::tan(site.lat);
  sC_.setZero();
  sCt_.setZero();
  sQg_.setZero();
  sQa_.setZero();
  sF_.setZero();
  sV_.setZero();
  isoG_ = cfg.arw.x() == cfg.arw.y() && cfg.arw.y() == cfg.arw.z();
  isoA_ = cfg.vrw.x() == cfg.vrw.y() && cfg.vrw.y() == cfg.vrw.z();
  qg_ = cfg.arw.x() * cfg.arw.x();
  qa_ = cfg.vrw.x() * cfg.vrw.x();
  layout_ = cfg.layout;
  na_ = layout_.extras();
  if (na_ > 0) {
    if (cfg.p0SigmaExtra.size() != na_)
      throw InputError("filter: the initial sigma of the states beyond the 15 has " +
                       std::to_string(cfg.p0SigmaExtra.size()) + " entries, the layout " + std::to_string(na_));
    modelTerms_ = (layout_.terms() & ~model_term::kTimeOffset) != 0;
    xa_.setZero(na_);
    qx_.setZero(na_);
    if (cfg.randomWalkExtra.size() == na_) qx_ = cfg.randomWalkExtra.array().square().matrix();
    Pxa_.setZero(kNumStates, na_);
    Paa_.setZero(na_, na_);
    Paa_.diagonal() = cfg.p0SigmaExtra.array().square().matrix();
    PhiA_.setZero(6, na_);
    mG_.setZero();
    mGt_.setZero();
    mF_.setZero();
    mFt_.setZero();
    mL_.setZero();
    mS_.setZero();
  }
}

StateVecX CalibrationFilter::fullX() const {
  StateVecX x(kNumStates + na_);
  x.head<kNumStates>() = x_;
  if (na_ > 0) x.tail(na_) = xa_;
  return x;
}

StateMatX CalibrationFilter::fullP() const {
  const int n = kNumStates + na_;
  StateMatX P(n, n);
  P.topLeftCorner<kNumStates, kNumStates>() = P_;
  if (na_ > 0) {
    P.topRightCorner(kNumStates, na_) = Pxa_;
    P.bottomLeftCorner(na_, kNumStates) = Pxa_.transpose();
    P.bottomRightCorner(na_, na_) = Paa_;
  }
  return P;
}

void CalibrationFilter::setFull(const StateVecX& x, const StateMatX& P) {
  x_ = x.head<kNumStates>();
  P_ = P.topLeftCorner<kNumStates, kNumStates>();
  if (na_ > 0) {
    xa_ = x.tail(na_);
    Pxa_ = P.topRightCorner(kNumStates, na_);
    Paa_ = P.bottomRightCorner(na_, na_);
  }
}

void CalibrationFilter::setImuInverses(const Mat3& gyroInverse, const Mat3& accelInverse) {
  Ginv_ = gyroInverse;
  Ainv_ = accelInverse;
}

void CalibrationFilter::accumulateModel(const Mat3& C, const Vec3& dth, const Vec3& dv, double dt, const Vec3& dw) {
  // After accumulate(): T_ already holds this step.
  const double tMid = T_ - 0.5 * dt;
  if (layout_.kg() >= 0)
    for (int j = 0; j < 3; ++j) {
      mG_.middleCols<3>(3 * j) += dth[j] * C;
      mGt_.middleCols<3>(3 * j) += (tMid * dth[j]) * C;
    }
  if (layout_.ka() >= 0 || layout_.gsens() >= 0)
    for (int j = 0; j < 3; ++j) {
      mF_.middleCols<3>(3 * j) += dv[j] * C;
      mFt_.middleCols<3>(3 * j) += (tMid * dv[j]) * C;
    }
  if (layout_.lever() >= 0 && dt > 0) {
    // The size effect of accelerometer i: e_i . ([dw x] + [w x]^2 dt) r_i (w = dtheta / dt).
    const Mat3 W = skew(dth / dt);
    const Mat3 L = skew(dw) + (W * W) * dt;
    for (int i = 1; i < 3; ++i)
      for (int k = 0; k < 3; ++k) mL_.col(3 * (i - 1) + k) += C.col(i) * L(i, k);
  }
  if (layout_.skew() >= 0 && dt > 0) mS_ += C * (dth.cross(dv) / dt);
}

void CalibrationFilter::modelColumns(double T, const Vec3& f, const Vec3& w_in, const Vec3& cor, const Mat3& Mpv) {
  // The columns of the IMU model's states (docs/algorithm.md, "The error model"), to second order
  // like eps and nabla: a gyro-type column c(t) in phi' = ... - C Ginv c gives
  //   phi rows -(I - T/2 [w_in x]) int C c dt,   dV rows -[f x] int (T - t) C c dt;
  // an accelerometer-type column a(t) in dV' = ... + C a gives
  //   dV rows (I - T/2 [cor x]) int C a dt,      phi rows (T/2) M_pv int C a dt.
  const Mat3 Iw = Mat3::Identity() - 0.5 * T * skew(w_in);
  const Mat3 Ic = Mat3::Identity() - 0.5 * T * skew(cor);
  const Mat3 fx = skew(f);
  auto gyroCol = [&](int at, const Mat3& S, const Mat3& St, int i) {
    const Vec3 g = S * Ginv_.col(i);
    const Vec3 g2 = (T * S - St) * Ginv_.col(i);
    PhiA_.col(at).head<3>() = -(Iw * g);
    PhiA_.col(at).tail<3>() = -(fx * g2);
  };
  auto accelCol = [&](int at, const Vec3& a) {
    PhiA_.col(at).tail<3>() = Ic * a;
    PhiA_.col(at).head<3>() = (0.5 * T) * (Mpv * PhiA_.col(at).tail<3>());
  };
  const int base = -kNumStates;  // layout index -> column of PhiA_
  if (layout_.kg() >= 0) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        gyroCol(base + layout_.kg() + 3 * i + j, mG_.middleCols<3>(3 * j), mGt_.middleCols<3>(3 * j), i);
    int k = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j <= i; ++j, ++k) accelCol(base + layout_.ka() + k, mF_.middleCols<3>(3 * j) * Ainv_.col(i));
    // eps and nabla pass through the inverses too: dw = Ginv d_eps, df = Ainv d_nabla.
    const Mat3 pe = Phi_.block<3, 3>(kPhi, kEps) * Ginv_, ve = Phi_.block<3, 3>(kDv, kEps) * Ginv_;
    const Mat3 vn = Phi_.block<3, 3>(kDv, kNabla) * Ainv_, pn = Phi_.block<3, 3>(kPhi, kNabla) * Ainv_;
    Phi_.block<3, 3>(kPhi, kEps) = pe;
    Phi_.block<3, 3>(kDv, kEps) = ve;
    Phi_.block<3, 3>(kDv, kNabla) = vn;
    Phi_.block<3, 3>(kPhi, kNabla) = pn;
  }
  if (layout_.gsens() >= 0)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        gyroCol(base + layout_.gsens() + 3 * i + j, mF_.middleCols<3>(3 * j), mFt_.middleCols<3>(3 * j), i);
  if (layout_.lever() >= 0)
    for (int k = 0; k < 6; ++k) accelCol(base + layout_.lever() + k, mL_.col(k));
  if (layout_.skew() >= 0) accelCol(base + layout_.skew(), mS_);
  mG_.setZero();
  mGt_.setZero();
  mF_.setZero();
  mFt_.setZero();
  mL_.setZero();
  mS_.setZero();
}

void CalibrationFilter::transition(Eigen::Matrix<double, 6, kNumStates>& phiTop, Eigen::Matrix<double, 6, 6>& Qd,
                                   TopExtra& phiExtra) {
  transition(phiTop, Qd);
  phiTop = Phi_.topRows<6>();
  phiExtra = PhiA_;
}

void CalibrationFilter::accumulate(const Mat3& C, const Vec3& f_n, const Vec3& v_n, double dt) {
  const double tMid = T_ + 0.5 * dt;
  sC_ += C * dt;
  sCt_ += C * (tMid * dt);
  // C Q C^T: with equal noise on the three axes it is q I whatever the attitude (isoG_, isoA_).
  auto addRotated = [&](Mat3& acc, const Vec3& sigma) {
    const Mat3 CQ = C * sigma.cwiseProduct(sigma).asDiagonal();
    acc.noalias() += (CQ * C.transpose()) * dt;
  };
  if (isoG_)
    sQg_.diagonal().array() += qg_ * dt;
  else
    addRotated(sQg_, cfg_.arw);
  if (isoA_)
    sQa_.diagonal().array() += qa_ * dt;
  else
    addRotated(sQa_, cfg_.vrw);
  sF_ += f_n * dt;
  sV_ += v_n * dt;
  T_ += dt;
}

void CalibrationFilter::transition(Eigen::Matrix<double, 6, kNumStates>& phiTop, Eigen::Matrix<double, 6, 6>& Qd) {
  const double T = T_;
  const Mat3 Cbar = sC_ / T;
  const Vec3 f = sF_ / T;
  const Vec3 v = sV_ / T;
  const Vec3 w_en(-v.y() / rm_, v.x() / rn_, v.x() * tanLat_ / rn_);
  const Vec3 w_in = w_ie_n_ + w_en;
  Mat3 Mpv = Mat3::Zero();
  Mpv(0, 1) = -1.0 / rm_;
  Mpv(1, 0) = 1.0 / rn_;
  Mpv(2, 0) = tanLat_ / rn_;

  // F has non-zero rows only for phi and dV (rows 0-5), and no alpha columns: F T is kept as
  // its top rows G, and F^2 needs only the 6x6 top-left block of G times G.
  Eigen::Matrix<double, 6, kNumStates> G = Eigen::Matrix<double, 6, kNumStates>::Zero();
  G.block<3, 3>(kPhi, kPhi) = -skew(w_in) * T;
  G.block<3, 3>(kPhi, kDv) = Mpv * T;
  G.block<3, 3>(kPhi, kEps) = -Cbar * T;
  G.block<3, 3>(kDv, kPhi) = skew(f) * T;
  G.block<3, 3>(kDv, kDv) = -skew(2.0 * w_ie_n_ + w_en) * T;
  G.block<3, 3>(kDv, kNabla) = Cbar * T;
  // Phi_'s rows 6-14 stay the identity's (set in the constructor): only the top rows are built.
  Phi_.topRows<6>().setIdentity();
  Phi_.topRows<6>() += G;
  // The second-order term G^2 / 2 only where it is kept: the phi and dV columns and the phi <- nabla
  // block (G[phi, dV] G[dV, nabla]); the eps columns and the dV <- nabla block are replaced below
  // and the alpha columns are zero.
  Phi_.topLeftCorner<6, 6>().noalias() += 0.5 * G.leftCols<6>().lazyProduct(G.leftCols<6>());
  Phi_.block<3, 3>(kPhi, kNabla).noalias() += 0.5 * G.block<3, 3>(kPhi, kDv).lazyProduct(G.block<3, 3>(kDv, kNabla));
  // The attitude-dependent blocks from exact sums over the IMU steps rather than the mean
  // attitude: phi <- eps is -int C dt, dV <- nabla is int C dt, dV <- eps is
  // -[f x] int (T - t) C dt (to second order).
  const Mat3 sC2 = T * sC_ - sCt_;
  Phi_.block<3, 3>(kPhi, kEps) = -sC_ + 0.5 * T * (skew(w_in) * sC_);
  Phi_.block<3, 3>(kDv, kNabla) = sC_ - 0.5 * T * skew(2.0 * w_ie_n_ + w_en) * sC_;
  Phi_.block<3, 3>(kDv, kEps) = -skew(f) * sC2;

  // Process noise: int Phi G Q G^T Phi^T dt to the leading order of each block (only the
  // phi/dV 6x6 block is non-zero).
  Qd.setZero();
  const Mat3 fx = skew(f);
  Qd.block<3, 3>(kPhi, kPhi) = sQg_;
  // int_0^T (T-t)^2 q dt = (q T) T^2/3 and int_0^T (T-t) q dt = (q T) T/2, with sQg_ = int C Qg C^T dt.
  Qd.block<3, 3>(kDv, kDv) = sQa_ + fx * sQg_ * fx.transpose() * (T * T / 3.0);
  Qd.block<3, 3>(kPhi, kDv) = 0.5 * T * sQg_ * fx.transpose();
  Qd.block<3, 3>(kDv, kPhi) = Qd.block<3, 3>(kPhi, kDv).transpose();
  if (modelTerms_) modelColumns(T, f, w_in, 2.0 * w_ie_n_ + w_en, Mpv);
  phiTop = Phi_.topRows<6>();
  T_ = 0.0;
  sC_.setZero();
  sCt_.setZero();
  sQg_.setZero();
  sQa_.setZero();
  sF_.setZero();
  sV_.setZero();
}

void CalibrationFilter::propagate() {
  if (T_ <= 0.0) return;
  const double T = T_;
  Eigen::Matrix<double, 6, kNumStates> phiTop;
  Eigen::Matrix<double, 6, 6> Qd;
  transition(phiTop, Qd);
  // Phi = I except rows 0-5 (phi, dV), whose alpha columns are zero. So
  //   (Phi P)_top = Phi_top[:, 0:12] P[0:12, :], the other rows are P's;
  //   (Phi P Phi^T)[top, top] = (Phi P)_top[:, 0:12] Phi_top[:, 0:12]^T, [top, rest] = (Phi P)_top[:, 6:15].
  const Eigen::Matrix<double, 6, 12> Pt = Phi_.topLeftCorner<6, 12>();
  const Eigen::Matrix<double, 6, kNumStates> M = Pt.lazyProduct(P_.topRows<12>());
  StateMat Pn = P_;
  Pn.topLeftCorner<6, 6>() = M.leftCols<12>().lazyProduct(Pt.transpose());
  Pn.topRightCorner<6, 9>() = M.rightCols<9>();
  Pn.bottomLeftCorner<9, 6>() = M.rightCols<9>().transpose();
  Pn.topLeftCorner<6, 6>() += Qd;
  P_ = Pn;
  symmetrize(P_);
  const Eigen::Matrix<double, 6, 1> xTop = Phi_.topRows<6>() * x_;
  x_.head<6>() = xTop;
  if (na_ == 0) return;
  // The extra states are constant (or random walks): Phi = [Phi11 B; 0 I] with B = PhiA_ in rows
  // phi and dV (zero for a time offset). P1a <- Phi11 P1a + B Paa, and P11 gets the coupling
  //   Phi11 P1a B^T + B Pa1 Phi11^T + B Paa B^T   (Y B^T in the phi/dV columns and its transpose).
  CrossMat Y = Phi_ * Pxa_;
  if (modelTerms_) {
    const Eigen::Matrix<double, kNumStates, 6> Z = Y.lazyProduct(PhiA_.transpose());
    P_.leftCols<6>() += Z;
    P_.topRows<6>() += Z.transpose();
    const TopExtra BP = PhiA_.lazyProduct(Paa_);
    P_.topLeftCorner<6, 6>() += BP.lazyProduct(PhiA_.transpose());
    Y.topRows<6>() += BP;
    x_.head<6>() += PhiA_ * xa_;
    symmetrize(P_);
  }
  Pxa_ = Y;
  Paa_.diagonal() += qx_ * T;
}

void CalibrationFilter::starModel(const Vec3& r_n, const Mat3& C_n_m, const Vec3& alphaNom, Vec3& rsPred,
                                  Eigen::Matrix<double, 3, kNumStates>& H) const {
  if (cfg_.model == MeasurementModel::Relinearized) {
    starModel(r_n, C_n_m, InstallationRotations(alphaNom), rsPred, H);
    return;
  }
  H.setZero();
  const Mat3 C_m_n = C_n_m.transpose();
  const Vec3 u = C_m_n * r_n;                                                   // star in m as the SINS sees it
  rsPred = u;                                                                   // ideal sensor, C_m_sp = I (eq. 7)
  H.block<3, 3>(0, kPhi) = C_m_n * skew(r_n);                                   // M2, eq. (8)
  H.block<3, 3>(0, kAlpha) = (cfg_.paperPrintedM1Sign ? -1.0 : 1.0) * skew(u);  // M1
}

void CalibrationFilter::starModel(const Vec3& r_n, const Mat3& C_n_m, const InstallationRotations& inst, Vec3& rsPred,
                                  Eigen::Matrix<double, 3, kNumStates>& H) {
  H.setZero();
  const Mat3 C_m_n = C_n_m.transpose();
  const Vec3 u = C_m_n * r_n;  // star in m as the SINS sees it
  rsPred = inst.C_s_m * u;
  // True r_s = C_s_m(alpha) C_m_n (I - [phi x]) r_n = C_s_m(alpha) C_m_n (r_n + r_n x phi).
  H.block<3, 3>(0, kPhi) = inst.C_s_m * C_m_n * skew(r_n);
  H.block<3, 3>(0, kAlpha) = installationTransposeJacobian(inst, u);
}

template <int M>
UpdateInfo CalibrationFilter::update(const Eigen::Matrix<double, M, kNumStates>& H,
                                     const Eigen::Matrix<double, M, 1>& z, const Eigen::Matrix<double, M, M>& R,
                                     bool gate) {
  using MatMN = Eigen::Matrix<double, M, kNumStates>;
  using MatNM = Eigen::Matrix<double, kNumStates, M>;
  UpdateInfo info;
  info.dof = M;
  const Eigen::Matrix<double, M, 1> nu = z - H * x_;
  const MatMN HP = H.lazyProduct(P_);
  const Eigen::Matrix<double, M, M> S = HP.lazyProduct(H.transpose()) + R;
  const Eigen::LLT<Eigen::Matrix<double, M, M>> llt(S);
  if (llt.info() != Eigen::Success) return info;
  info.nis = nu.dot(llt.solve(nu));
  constexpr int kShown = M < 3 ? M : 3;  // UpdateInfo::innovation holds 3
  for (int i = 0; i < kShown; ++i) info.innovation[i] = nu[i];
  if (gate && cfg_.gateChi2 > 0.0 && info.nis > cfg_.gateChi2) return info;
  const MatNM K = llt.solve(HP).transpose();  // P H^T S^-1
  x_ += K * nu;
  // Joseph form: A = (I - K H) P, P+ = A (I - K H)^T + K R K^T (coefficient-wise products: at
  // this size they beat the blocked GEMM path).
  const StateMat A = P_ - K.lazyProduct(HP);
  const MatNM AHt = A.lazyProduct(H.transpose());
  const MatNM KR = K.lazyProduct(R);
  P_ = A - AHt.lazyProduct(K.transpose()) + KR.lazyProduct(K.transpose());
  symmetrize(P_);
  if (na_ > 0) {
    const Eigen::Matrix<double, M, M> Si = llt.solve(Eigen::Matrix<double, M, M>::Identity());
    const MatNM B1 = AHt - KR;
    updateExtras<M>(H, HP, Si, R, &nu, K, B1);
  }
  info.accepted = true;
  return info;
}

template <int M>
void CalibrationFilter::updateExtras(const Eigen::Matrix<double, M, kNumStates>& H,
                                     const Eigen::Matrix<double, M, kNumStates>& HP0,
                                     const Eigen::Matrix<double, M, M>& Si, const Eigen::Matrix<double, M, M>& R,
                                     const Eigen::Matrix<double, M, 1>* nu,
                                     const Eigen::Matrix<double, kNumStates, M>& K,
                                     const Eigen::Matrix<double, kNumStates, M>& B1) {
  // With H zero on the extra states: HPa = H P1a, Ka = HPa^T S^-1; Joseph form per block,
  //   A1a = P1a - K HPa, Aa1 = Pa1 - Ka HP, Aaa = Paa - Ka HPa, Ba = Aa1 H^T - Ka R,
  //   P1a+ = A1a - B1 Ka^T, Paa+ = Aaa - Ba Ka^T.
  using MatMA = Eigen::Matrix<double, M, Eigen::Dynamic, 0, M, kMaxStates - kNumStates>;
  using MatAM = Eigen::Matrix<double, Eigen::Dynamic, M, 0, kMaxStates - kNumStates, M>;
  using MatA1 = Eigen::Matrix<double, Eigen::Dynamic, kNumStates, 0, kMaxStates - kNumStates, kNumStates>;
  const MatMA HPa = H.lazyProduct(Pxa_);
  const MatAM Ka = HPa.transpose().lazyProduct(Si);
  if (nu) xa_ += Ka * (*nu);
  const CrossMat A1a = Pxa_ - K.lazyProduct(HPa);
  const MatA1 Aa1 = Pxa_.transpose() - Ka.lazyProduct(HP0);
  const ExtraMat Aaa = Paa_ - Ka.lazyProduct(HPa);
  const MatAM Ba = Aa1.lazyProduct(H.transpose()) - Ka.lazyProduct(R);
  Pxa_ = A1a - B1.lazyProduct(Ka.transpose());
  Paa_ = Aaa - Ba.lazyProduct(Ka.transpose());
  Paa_ = (0.5 * (Paa_ + Paa_.transpose())).eval();
}

UpdateInfo CalibrationFilter::updateStar(const Vec3& r_s, const Vec3& r_n, const Mat3& C_n_m, const Vec3& alphaNom,
                                         double sigmaX, double sigmaY) {
  Vec3 rp;
  Eigen::Matrix<double, 3, kNumStates> H3;
  starModel(r_n, C_n_m, alphaNom, rp, H3);
  // Tangent-plane basis at the predicted direction (e1 along the sensor x axis projected). The
  // along-star component of r_s - rp is second order and carries no information.
  const Eigen::Matrix<double, 2, 3> E = tangentBasis(rp);
  Eigen::Matrix2d R = Eigen::Matrix2d::Zero();
  R(0, 0) = sigmaX * sigmaX;
  R(1, 1) = sigmaY * sigmaY;
  if (cfg_.model != MeasurementModel::Relinearized) {
    const Eigen::Matrix<double, 2, kNumStates> H = E * H3;
    const Eigen::Vector2d z = E * (r_s - rp);
    return update<2>(H, z, R, true);
  }
  // Iterated update (Gauss-Newton on the exact eq. (1) model): relinearise about the updated
  // estimate until the step is negligible. One iteration is the ordinary EKF; large installation
  // errors (degrees) need a few. Gating uses the first (prior) linearisation.
  // Second-order term: while the rotation between sensor and sky is still uncertain by theta,
  // the neglected curvature (theta x (theta x u))/2 has a variance of about (tr P_theta)^2 / 4 per
  // axis (second-order EKF). Adding it to R keeps early updates from overconfidence when the
  // installation error is degrees; it vanishes as P shrinks (below 1e-3" once sigma < 10").
  {
    const double trTheta = P_.block<3, 3>(kAlpha, kAlpha).trace() + P_.block<3, 3>(kPhi, kPhi).trace();
    const double var2 = 0.25 * trTheta * trTheta;
    R(0, 0) += var2;
    R(1, 1) += var2;
  }
  using Mat2N = Eigen::Matrix<double, 2, kNumStates>;
  Mat2N H = E * H3;
  Eigen::Vector2d z = E * (r_s - rp);
  StateVec xi = x_;
  const StateVec x0 = x_;
  const StateMat P0 = P_;
  ExtraVec xaNew = xa_;
  UpdateInfo info;
  for (int it = 0; it < 10; ++it) {
    const Mat2N HP0 = starHP(H, P0);
    const Eigen::Matrix2d S = timesStarHt(HP0, H) + R;
    Eigen::Matrix2d Si;
    if (!inverse2(S, Si)) return info;
    // Innovation about x_i: z_i = E (r_s - h(x_i)), linear term H (x0 - x_i).
    const Eigen::Vector2d nu = z - H * (x0 - xi);
    if (it == 0) {
      info.dof = 2;
      info.nis = nu.dot(Si * nu);
      info.innovation.head<2>() = nu;
      if (cfg_.gateChi2 > 0.0 && info.nis > cfg_.gateChi2) return info;
    }
    const Eigen::Matrix<double, kNumStates, 2> K = HP0.transpose().lazyProduct(Si);  // S symmetric
    const StateVec xn = x0 + K * nu;
    if (na_ > 0) xaNew = xa_ + (H.lazyProduct(Pxa_)).transpose() * (Si * nu);
    // Converged when the attitude and installation parts move by less than 1e-9 rad (0.2 mas).
    const double step =
        std::max((xn - xi).segment<3>(kPhi).cwiseAbs().maxCoeff(), (xn - xi).segment<3>(kAlpha).cwiseAbs().maxCoeff());
    xi = xn;
    if (step < 1e-9) break;
    // Relinearise at x_i: true C_n_m = Rot(phi_i) Chat, alpha = alphaNom + dalpha_i.
    const Mat3 Ci = rotvecToDcm(xi.segment<3>(kPhi)) * C_n_m;
    starModel(r_n, Ci, alphaNom + xi.segment<3>(kAlpha), rp, H3);
    H = E * H3;
    z = E * (r_s - rp);
  }
  // Covariance with the final linearisation (Joseph form, P+ = A - (A H^T - K R) K^T).
  const Mat2N HP0 = starHP(H, P0);
  const Eigen::Matrix2d S = timesStarHt(HP0, H) + R;
  Eigen::Matrix2d Si;
  if (!inverse2(S, Si)) return info;
  const Eigen::Matrix<double, kNumStates, 2> K = HP0.transpose().lazyProduct(Si);
  const StateMat A = P0 - K.lazyProduct(HP0);
  const Eigen::Matrix<double, kNumStates, 2> B = timesStarHt(A, H) - K.lazyProduct(R);
  P_ = A - B.lazyProduct(K.transpose());
  symmetrize(P_);
  x_ = xi;
  if (na_ > 0) {
    updateExtras<2>(H, HP0, Si, R, nullptr, K, B);
    xa_ = xaNew;
  }
  info.accepted = true;
  return info;
}

UpdateInfo CalibrationFilter::updateVelocity(const Vec3& v_n, const Vec3& v_ref, double sigma) {
  // H = [0 I 0 0 0] selects dV: the products of the general update reduce to row and column picks.
  UpdateInfo info;
  info.dof = 3;
  const Vec3 nu = (v_n - v_ref) - x_.segment<3>(kDv);
  const Mat3 R = Mat3::Identity() * sigma * sigma;
  const Eigen::Matrix<double, 3, kNumStates> HP = P_.middleRows<3>(kDv);
  const Mat3 S = HP.middleCols<3>(kDv) + R;
  // S is 3x3 symmetric: its closed-form inverse (the LLT checks it is positive definite).
  const Eigen::LLT<Mat3> llt(S);
  if (llt.info() != Eigen::Success) return info;
  const Mat3 Si = S.inverse();
  info.nis = nu.dot(Si * nu);
  info.innovation = nu;
  const Eigen::Matrix<double, kNumStates, 3> K = HP.transpose().lazyProduct(Si);
  x_ += K * nu;
  // Joseph form with H = [0 I 0 0 0]: A = P - K HP, P+ = A - A H^T K^T + s^2 K K^T.
  const StateMat A = P_ - K.lazyProduct(HP);
  const Eigen::Matrix<double, kNumStates, 3> B = A.middleCols<3>(kDv) - (sigma * sigma) * K;
  P_ = A - B.lazyProduct(K.transpose());
  symmetrize(P_);
  if (na_ > 0) {
    Eigen::Matrix<double, 3, kNumStates> H = Eigen::Matrix<double, 3, kNumStates>::Zero();
    H.middleCols<3>(kDv).setIdentity();
    updateExtras<3>(H, HP, Si, R, &nu, K, B);
  }
  info.accepted = true;
  return info;
}

template void CalibrationFilter::updateExtras<2>(const Eigen::Matrix<double, 2, kNumStates>&,
                                                 const Eigen::Matrix<double, 2, kNumStates>&, const Eigen::Matrix2d&,
                                                 const Eigen::Matrix2d&, const Eigen::Vector2d*,
                                                 const Eigen::Matrix<double, kNumStates, 2>&,
                                                 const Eigen::Matrix<double, kNumStates, 2>&);
template void CalibrationFilter::updateExtras<3>(const Eigen::Matrix<double, 3, kNumStates>&,
                                                 const Eigen::Matrix<double, 3, kNumStates>&, const Eigen::Matrix3d&,
                                                 const Eigen::Matrix3d&, const Eigen::Vector3d*,
                                                 const Eigen::Matrix<double, kNumStates, 3>&,
                                                 const Eigen::Matrix<double, kNumStates, 3>&);

CalibrationFilter::ExtraVec CalibrationFilter::takeExtraFeedback() {
  ExtraVec fb = xa_;
  xa_.setZero(na_);
  return fb;
}

StateVec CalibrationFilter::takeFeedback() {
  StateVec fb = StateVec::Zero();
  const int n = cfg_.model == MeasurementModel::PaperLinear ? kAlpha : kNumStates;
  fb.head(n) = x_.head(n);
  x_.head(n).setZero();
  return fb;
}

}  // namespace starcal
