// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file transports.h
/// Receiving transports for the live link: UDP (QUdpSocket), TCP client or one-connection
/// server (QTcpSocket, QTcpServer), serial (QSerialPort). They only move bytes: each chunk
/// goes, with its monotonic receipt time, to a callback that records it and hands it to the
/// core's LiveSession. Listeners bind to the URL's host, 127.0.0.1 unless asked otherwise.
/// Must live on a thread with a Qt event loop.
#include <functional>
#include <memory>

#include <QByteArray>
#include <QString>

#include "link/link_url.h"
#include "receiver/recording.h"

class QUdpSocket;
class QTcpServer;
class QTcpSocket;
class QSerialPort;
class QObject;

namespace starcal::app {

/// Monotonic nanoseconds (QElapsedTimer, process-wide epoch).
qint64 monotonicNs();

class LinkReceiver {
 public:
  using DataFn = std::function<void(live::RecordKind, const QByteArray&, qint64 rx_ns)>;
  using ClosedFn = std::function<void(const QString& why)>;
  LinkReceiver(const link::LinkUrl& url, DataFn onData, ClosedFn onClosed);
  ~LinkReceiver();
  /// Binds, listens or connects; returns an error text, empty on success.
  QString open();
  /// The address in use, with the port actually bound (e.g. "udp://127.0.0.1:40123").
  QString where() const;
  /// Called when a TCP client connects (listen mode) or the TCP connection is made; may be empty.
  std::function<void()> onConnected;

 private:
  void readTcp();
  link::LinkUrl url_;
  DataFn onData_;
  ClosedFn onClosed_;
  std::unique_ptr<QObject> ctx_;
  QUdpSocket* udp_ = nullptr;
  QTcpServer* server_ = nullptr;
  QTcpSocket* tcp_ = nullptr;
  QSerialPort* serial_ = nullptr;
};

}  // namespace starcal::app
