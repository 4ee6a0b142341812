// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file cli_test_util.h
/// Shared by the tests that run starcal-cli end to end (tst_cli, tst_cli_design,
/// tst_hostile_cli): running the program with a timeout, reading its JSON output, and writing a
/// recording of the simulated device.
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QString>
#include <QStringList>

#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "receiver/live_pipeline.h"
#include "receiver/recording.h"
#include "scenario.h"
#include "simdevice/sim_device.h"

namespace starcal::testutil {

/// What a run of starcal-cli gave: exit code (-1 crashed, -2 timed out and killed), its output
/// and its run time.
struct Out {
  int code = -1;
  QString out, err;
  qint64 ms = 0;
};

inline const QString& cliPath() {
  static const QString p = QStringLiteral(STARCAL_BINARY_DIR "/app/starcal-cli");
  return p;
}

/// Runs starcal-cli with args; kills it after timeoutMs (code -2, err "timed out").
inline Out cli(const QStringList& args, int timeoutMs = 600000) {
  QProcess p;
  QElapsedTimer t;
  t.start();
  p.start(cliPath(), args);
  if (!p.waitForFinished(timeoutMs)) {
    p.kill();
    p.waitForFinished();
    return {-2, {}, QStringLiteral("timed out"), t.elapsed()};
  }
  return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, QString::fromUtf8(p.readAllStandardOutput()),
          QString::fromUtf8(p.readAllStandardError()), t.elapsed()};
}

/// The JSON in file f; null when it cannot be opened (a parse error throws, failing the test).
inline nlohmann::json readJson(const QString& f) {
  QFile file(f);
  if (!file.open(QIODevice::ReadOnly)) return nlohmann::json();
  return nlohmann::json::parse(file.readAll().toStdString());
}

/// A recording of the simulated device playing scenario JSON text (one datagram per frame,
/// 0.1 ms apart in receive time).
inline void writeRecording(const QString& path, const char* scenarioJson) {
  const Scenario sc = Scenario::fromJson(nlohmann::json::parse(scenarioJson), "test");
  const live::LiveOptions lo = live::LivePipeline::optionsFor(sc);
  live::RecordingWriter w(path.toStdString(), live::LivePipeline::header(sc, lo, "udp://127.0.0.1:0"));
  live::SimDevice dev(sc, sc.seed);
  std::vector<live::OutFrame> frames;
  std::int64_t rx = 1'000'000'000;
  while (dev.next(frames)) {
    for (const auto& f : frames) w.append(live::RecordKind::Datagram, rx += 100'000, f.bytes.data(), f.bytes.size());
    frames.clear();
  }
  w.flush();
}

}  // namespace starcal::testutil
