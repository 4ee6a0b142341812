// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file imu_compensate.h
/// `starcal-cli compensate` (docs/formats.md, "Compensating a device log"): a calibration summary's
/// IMU model applied to a device IMU log, written back in the log's own layout. The summary gives
/// eps, nabla, Kg and Ka (and any optional term it estimated) in the IMU frame m; each sample is
/// taken into m through the log's axis map, corrected with ImuCompensation (core/imu_model.h):
///   increments: dtheta = (I + Kg)^-1 (dtheta_meas - eps h),  dv = (I + Ka)^-1 (dv_meas - nabla h)
///   rates:      w      = (I + Kg)^-1 (w_meas - eps),         f  = (I + Ka)^-1 (f_meas - nabla)
/// (h the sample's interval: its time minus the previous sample's; the first sample's, the
/// second's) and put back into the log's axes and units. Every line of the log is in the output
/// in its place: comments, headers and blank lines as they are, sample lines with only their six
/// values changed. Plain C++20, no Qt.
#include <cstdint>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "imu_model.h"
#include "logs/log_reader.h"

namespace starcal::live {

/// The IMU model of a calibration summary (SI, frame m).
struct ImuCalibration {
  std::string file;
  ImuErrors errors;  ///< Kg, Ka and the optional terms the summary estimated
  Vec3 eps = Vec3::Zero(), nabla = Vec3::Zero();
};
/// From a summary JSON's "final" estimates (runSummaryJson; `run --json`, `calibrate --json`).
/// InputError "calibration FILE: no Kg/Ka: calibrate with model \"scale_misalignment\"" when the
/// summary has no Kg or Ka, or naming the field that is missing or not a number.
ImuCalibration imuCalibrationFromSummary(const nlohmann::json& summary, const std::string& file);
/// Reads the summary file (errors name it), then imuCalibrationFromSummary.
ImuCalibration readImuCalibration(const std::string& path);

struct CompensateReport {
  std::uint64_t lines = 0;    ///< lines of the log, every one written
  std::uint64_t samples = 0;  ///< sample lines corrected
  std::string format, layout;
  bool rates = false;
};
/// Writes the compensated log to out (a new file: an existing one is refused; on any error the
/// partial output is removed). Errors name the file, line and column (the log readers' own).
CompensateReport compensateImuLog(const std::string& in, const ImuLogOptions& opt, const ImuCalibration& cal,
                                  const std::string& out);

}  // namespace starcal::live
