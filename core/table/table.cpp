// SPDX-License-Identifier: GPL-3.0-or-later
#include "table/table.h"

#include <cmath>

namespace starcal::table {

const char* axisModeName(AxisMode m) {
  switch (m) {
    case AxisMode::Off: return "off";
    case AxisMode::Position: return "position";
    case AxisMode::Rate: return "rate";
    case AxisMode::Unknown: break;
  }
  return "unknown";
}

const char* interlockName(Interlock i) {
  switch (i) {
    case Interlock::Closed: return "closed";
    case Interlock::Open: return "open";
    case Interlock::Fault: return "fault";
    case Interlock::Unknown: break;
  }
  return "unknown";
}

const char* requestName(TableRequest::Kind k) {
  using K = TableRequest::Kind;
  switch (k) {
    case K::Identify: return "identify";
    case K::QueryLimits: return "limits query";
    case K::SetLimits: return "limits";
    case K::SetMode: return "mode";
    case K::QueryMode: return "mode query";
    case K::DemandPosition: return "position demand";
    case K::DemandDelta: return "relative move";
    case K::DemandRate: return "rate demand";
    case K::InterlockClose: return "interlock close";
    case K::InterlockOpen: return "interlock open";
    case K::InterlockReset: return "interlock reset";
    case K::Lockout: return "lockout";
    case K::Poll: return "readback";
    case K::Stop: return "stop";
  }
  return "?";
}

const char* settleStatusName(SettleStatus s) {
  switch (s) {
    case SettleStatus::Idle: return "idle";
    case SettleStatus::Waiting: return "waiting";
    case SettleStatus::Settled: return "settled";
    case SettleStatus::TimedOut: return "timed out";
    case SettleStatus::Failed: return "failed";
  }
  return "?";
}

bool TableReading::anyFaster(double threshold) const {
  for (const AxisReading& a : axes)
    if (std::abs(a.rate) > threshold) return true;
  return false;
}

}  // namespace starcal::table
