// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file table_link.h
/// TableLink: the transport to a motion table's controller (docs/table.md): a TCP client
/// (tcp://HOST:PORT; ACUTROL controllers listen on 9888) or a serial line (serial:///dev/ttyS0),
/// both of which StarCal's device links already use. It only moves bytes and time: every 10 ms it
/// ticks its user (the core's TableRun, or a bare TableSession for the Table dock's jog) and
/// writes what the user has to send. It connects, retrying for `connectTimeout`; when the link
/// drops it tells the user at once and tries to reconnect for `reconnectWindow` (so that a stop
/// can still go out). Must live on a thread with a Qt event loop.
#include <functional>
#include <memory>
#include <string>

#include <QString>

#include "link/link_url.h"

class QObject;
class QTcpSocket;
class QSerialPort;
class QTimer;

namespace starcal::app {

class TableLink {
 public:
  struct Options {
    double connectTimeout = 10.0;   ///< s to reach the controller at the start
    double reconnectWindow = 1.0;   ///< s of reconnection attempts after a drop
    int tickMs = 10;
  };
  /// The user of the link (callbacks are called on the link's thread).
  struct Hooks {
    std::function<void(const char*, std::size_t, std::int64_t rx_ns)> bytes;
    std::function<void(std::int64_t now_ns)> tick;
    std::function<std::string()> output;  ///< what to write now
    std::function<void(std::int64_t now_ns, const std::string& why)> closed;
    std::function<void(std::int64_t now_ns)> opened;
  };
  TableLink(const link::LinkUrl& url, Hooks hooks, Options opt);
  TableLink(const link::LinkUrl& url, Hooks hooks);
  ~TableLink();
  TableLink(const TableLink&) = delete;
  TableLink& operator=(const TableLink&) = delete;

  /// Starts connecting and ticking; an error text when the URL cannot be a table link.
  QString open();
  /// Stops ticking and closes the link.
  void close();
  bool connected() const { return up_; }
  QString where() const;

 private:
  void connectTcp();
  void onUp();
  void onDown(const std::string& why);
  link::LinkUrl url_;
  Hooks hooks_;
  Options opt_;
  std::unique_ptr<QObject> ctx_;
  QTcpSocket* tcp_ = nullptr;
  QSerialPort* serial_ = nullptr;
  QTimer* tick_ = nullptr;
  QTimer* retry_ = nullptr;
  bool up_ = false, everUp_ = false, closed_ = false, reportedDown_ = false;
  std::int64_t tryUntil_ = 0;
  std::string lastError_;
};

/// "tcp://HOST:PORT" or "serial:///dev/ttyX[?baud=...]" as a table link; InputError otherwise
/// (a UDP or listening URL cannot reach a controller).
link::LinkUrl parseTableUrl(const std::string& s);

}  // namespace starcal::app
