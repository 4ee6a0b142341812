// SPDX-License-Identifier: GPL-3.0-or-later
#include "imu_model.h"

#include <nlohmann/json.hpp>

#include "units.h"

namespace starcal {

bool ImuErrors::any() const {
  return !Kg.isZero(0.0) || !Ka.isZero(0.0) || !Gs.isZero(0.0) || !leverY.isZero(0.0) || !leverZ.isZero(0.0) ||
         skew != 0.0;
}

bool ImuErrors::operator==(const ImuErrors& o) const {
  return Kg == o.Kg && Ka == o.Ka && Gs == o.Gs && leverY == o.leverY && leverZ == o.leverZ && skew == o.skew;
}

Vec3 rawGyro(const ImuErrors& e, const Vec3& dtheta, const Vec3& dv) { return dtheta + e.Kg * dtheta + e.Gs * dv; }

Vec3 rawAccel(const ImuErrors& e, const Vec3& dv, const Vec3& dw, const Mat3& W2) {
  Vec3 a = dv;
  // Each accelerometer measures the specific force at its own place along its own axis:
  // e_i . (w' x r_i + w x (w x r_i)), integrated over the sample.
  a.y() += dw.cross(e.leverY).y() + (W2 * e.leverY).y();
  a.z() += dw.cross(e.leverZ).z() + (W2 * e.leverZ).z();
  return a + e.Ka * a;
}

void ImuCompensation::set(const ImuErrors& e) {
  e_ = e;
  Ginv_ = (Mat3::Identity() + e.Kg).inverse();
  Ainv_ = (Mat3::Identity() + e.Ka).inverse();
  size_ = !e.leverY.isZero(0.0) || !e.leverZ.isZero(0.0);
  skew_ = e.skew != 0.0;
  gs_ = !e.Gs.isZero(0.0);
}

void ImuCompensation::apply(const Vec3& dtheta, const Vec3& dv, double h, const Vec3& eps, const Vec3& nabla,
                            Vec3& dthetaC, Vec3& dvC) {
  const Vec3 dv1 = Ainv_ * (dv - nabla * h);
  dthetaC = gs_ ? Vec3(Ginv_ * (dtheta - eps * h - e_.Gs * dv1)) : Vec3(Ginv_ * (dtheta - eps * h));
  dvC = dv1;
  const Vec3 w = h > 0 ? Vec3(dthetaC / h) : Vec3::Zero();
  dw_ = havePrev_ ? Vec3(w - prevW_) : Vec3::Zero();
  prevW_ = w;
  havePrev_ = true;
  if (size_) {
    const Mat3 W2 = skew(w) * skew(w) * h;
    dvC.y() -= dw_.cross(e_.leverY).y() + (W2 * e_.leverY).y();
    dvC.z() -= dw_.cross(e_.leverZ).z() + (W2 * e_.leverZ).z();
  }
  if (skew_ && h > 0) dvC -= e_.skew * dthetaC.cross(dv1) / h;
}

nlohmann::json imuErrorsJson(const ImuErrors& e) {
  using nlohmann::json;
  const double ppm = 1e6, as = 1.0 / units::kArcsec;
  auto mat = [](const Mat3& m, double k) {
    json a = json::array();
    for (int i = 0; i < 3; ++i) a.push_back({m(i, 0) * k, m(i, 1) * k, m(i, 2) * k});
    return a;
  };
  return {{"gyro_scale_ppm", {e.Kg(0, 0) * ppm, e.Kg(1, 1) * ppm, e.Kg(2, 2) * ppm}},
          {"gyro_misalignment_arcsec",
           {e.Kg(0, 1) * as, e.Kg(0, 2) * as, e.Kg(1, 0) * as, e.Kg(1, 2) * as, e.Kg(2, 0) * as, e.Kg(2, 1) * as}},
          {"accel_scale_ppm", {e.Ka(0, 0) * ppm, e.Ka(1, 1) * ppm, e.Ka(2, 2) * ppm}},
          {"accel_misalignment_arcsec", {e.Ka(1, 0) * as, e.Ka(2, 0) * as, e.Ka(2, 1) * as}},
          {"Kg", mat(e.Kg, 1.0)},
          {"Ka", mat(e.Ka, 1.0)},
          {"gyro_g_sensitivity_deg_h_g", mat(e.Gs, units::kG0 / units::kDegPerHour)},
          {"accel_lever_arm_cm",
           {e.leverY.x() * 100, e.leverY.y() * 100, e.leverY.z() * 100, e.leverZ.x() * 100, e.leverZ.y() * 100,
            e.leverZ.z() * 100}},
          {"time_skew_ms", e.skew * 1e3}};
}

}  // namespace starcal
