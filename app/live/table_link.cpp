// SPDX-License-Identifier: GPL-3.0-or-later
#include "table_link.h"

#include <QObject>
#include <QSerialPort>
#include <QTcpSocket>
#include <QTimer>

#include "error.h"
#include "transports.h"

namespace starcal::app {

link::LinkUrl parseTableUrl(const std::string& s) {
  const link::LinkUrl u = link::parseLinkUrl(s);
  using S = link::LinkUrl::Scheme;
  if (u.scheme == S::Udp) throw InputError("--table " + s + ": a table is reached over tcp://HOST:PORT or serial://");
  if (u.scheme == S::Tcp && u.listen)
    throw InputError("--table " + s + ": the table's controller listens; connect to it (no ?listen=1)");
  if (u.scheme == S::Tcp && u.port == 0) throw InputError("--table " + s + ": expected a port (ACUTROL: 9888)");
  return u;
}

TableLink::TableLink(const link::LinkUrl& url, Hooks hooks, Options opt)
    : url_(url), hooks_(std::move(hooks)), opt_(opt), ctx_(std::make_unique<QObject>()) {}

TableLink::TableLink(const link::LinkUrl& url, Hooks hooks) : TableLink(url, std::move(hooks), Options{}) {}

TableLink::~TableLink() { close(); }

QString TableLink::where() const { return QString::fromStdString(url_.toString()); }

void TableLink::connectTcp() {
  if (tcp_) {
    tcp_->disconnect(ctx_.get());
    tcp_->abort();
    tcp_->deleteLater();
  }
  tcp_ = new QTcpSocket(ctx_.get());
  QTcpSocket* s = tcp_;
  QObject::connect(s, &QTcpSocket::connected, ctx_.get(), [this, s] {
    if (s != tcp_) return;
    s->setSocketOption(QAbstractSocket::LowDelayOption, 1);
    onUp();
  });
  QObject::connect(s, &QTcpSocket::readyRead, ctx_.get(), [this, s] {
    const QByteArray b = s->readAll();
    if (!b.isEmpty() && hooks_.bytes) hooks_.bytes(b.constData(), static_cast<std::size_t>(b.size()), monotonicNs());
  });
  QObject::connect(s, &QTcpSocket::disconnected, ctx_.get(), [this, s] {
    if (s == tcp_) onDown("the table closed the connection");
  });
  QObject::connect(s, &QTcpSocket::errorOccurred, ctx_.get(), [this, s](QAbstractSocket::SocketError) {
    if (s != tcp_) return;
    lastError_ = s->errorString().toStdString();
    if (up_) onDown("tcp: " + lastError_);
  });
  s->connectToHost(QString::fromStdString(url_.host.empty() ? "127.0.0.1" : url_.host), url_.port);
}

void TableLink::onUp() {
  up_ = true;
  everUp_ = true;
  reportedDown_ = false;
  if (hooks_.opened) hooks_.opened(monotonicNs());
}

void TableLink::onDown(const std::string& why) {
  if (closed_) return;
  const bool was = up_;
  up_ = false;
  if (!reportedDown_ && hooks_.closed) {
    reportedDown_ = true;
    hooks_.closed(monotonicNs(), why);
  }
  if (was && url_.scheme == link::LinkUrl::Scheme::Tcp) tryUntil_ = monotonicNs() + static_cast<std::int64_t>(opt_.reconnectWindow * 1e9);
}

QString TableLink::open() {
  closed_ = false;
  tick_ = new QTimer(ctx_.get());
  tick_->setInterval(opt_.tickMs);
  QObject::connect(tick_, &QTimer::timeout, ctx_.get(), [this] {
    const std::int64_t now = monotonicNs();
    if (hooks_.tick) hooks_.tick(now);
    if (!up_ || !hooks_.output) return;
    const std::string out = hooks_.output();
    if (out.empty()) return;
    if (tcp_) {
      tcp_->write(out.data(), static_cast<qint64>(out.size()));
      tcp_->flush();
    } else if (serial_) {
      serial_->write(out.data(), static_cast<qint64>(out.size()));
    }
  });
  if (url_.scheme == link::LinkUrl::Scheme::Tcp) {
    tryUntil_ = monotonicNs() + static_cast<std::int64_t>(opt_.connectTimeout * 1e9);
    retry_ = new QTimer(ctx_.get());
    retry_->setInterval(100);
    QObject::connect(retry_, &QTimer::timeout, ctx_.get(), [this] {
      if (up_ || closed_) return;
      if (tcp_ && tcp_->state() == QAbstractSocket::ConnectingState) return;
      if (monotonicNs() > tryUntil_) {
        if (!reportedDown_ && hooks_.closed) {
          reportedDown_ = true;
          hooks_.closed(monotonicNs(), everUp_ ? "the table link dropped and did not come back"
                                               : "cannot connect to " + url_.toString() +
                                                     (lastError_.empty() ? "" : ": " + lastError_));
        }
        return;
      }
      connectTcp();
    });
    connectTcp();
    retry_->start();
  } else {
    serial_ = new QSerialPort(QString::fromStdString(url_.device), ctx_.get());
    if (!serial_->open(QIODevice::ReadWrite))
      return "table: cannot open " + serial_->portName() + ": " + serial_->errorString();
    serial_->setBaudRate(static_cast<qint32>(url_.baud));
    serial_->setDataBits(static_cast<QSerialPort::DataBits>(url_.data_bits));
    serial_->setParity(url_.parity == 'E'   ? QSerialPort::EvenParity
                       : url_.parity == 'O' ? QSerialPort::OddParity
                                            : QSerialPort::NoParity);
    serial_->setStopBits(url_.stop_bits == 2 ? QSerialPort::TwoStop : QSerialPort::OneStop);
    serial_->setFlowControl(url_.rts_cts ? QSerialPort::HardwareControl : QSerialPort::NoFlowControl);
    QObject::connect(serial_, &QSerialPort::readyRead, ctx_.get(), [this] {
      const QByteArray b = serial_->readAll();
      if (!b.isEmpty() && hooks_.bytes) hooks_.bytes(b.constData(), static_cast<std::size_t>(b.size()), monotonicNs());
    });
    QObject::connect(serial_, &QSerialPort::errorOccurred, ctx_.get(), [this](QSerialPort::SerialPortError e) {
      if (e == QSerialPort::ResourceError) onDown("serial: " + serial_->errorString().toStdString());
    });
    QTimer::singleShot(0, ctx_.get(), [this] { onUp(); });
  }
  tick_->start();
  return {};
}

void TableLink::close() {
  if (closed_) return;
  closed_ = true;
  if (tick_) tick_->stop();
  if (retry_) retry_->stop();
  if (tcp_) {
    tcp_->disconnect(ctx_.get());
    tcp_->flush();
    tcp_->disconnectFromHost();
  }
  if (serial_) serial_->close();
  up_ = false;
}

}  // namespace starcal::app
