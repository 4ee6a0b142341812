// SPDX-License-Identifier: GPL-3.0-or-later
#include "transports.h"

#include <QElapsedTimer>
#include <QHostAddress>
#include <QHostInfo>
#include <QNetworkDatagram>
#include <QSerialPort>
#include <QTcpServer>
#include <QTcpSocket>
#include <QUdpSocket>

namespace starcal::app {

qint64 monotonicNs() {
  static QElapsedTimer t = [] {
    QElapsedTimer e;
    e.start();
    return e;
  }();
  return t.nsecsElapsed();
}

namespace {
/// An address, or a host name (protocol.md 11 allows them: "localhost", the machine's name).
bool resolve(const QString& host, QHostAddress& addr) {
  if (addr.setAddress(host)) return true;
  if (host.compare("localhost", Qt::CaseInsensitive) == 0) {
    addr = QHostAddress(QHostAddress::LocalHost);
    return true;
  }
  const QHostInfo info = QHostInfo::fromName(host);
  for (const QHostAddress& a : info.addresses())
    if (a.protocol() == QAbstractSocket::IPv4Protocol) {
      addr = a;
      return true;
    }
  if (!info.addresses().isEmpty()) {
    addr = info.addresses().first();
    return true;
  }
  return false;
}
}  // namespace

LinkReceiver::LinkReceiver(const link::LinkUrl& url, DataFn onData, ClosedFn onClosed)
    : url_(url), onData_(std::move(onData)), onClosed_(std::move(onClosed)), ctx_(std::make_unique<QObject>()) {}

LinkReceiver::~LinkReceiver() = default;

QString LinkReceiver::open() {
  using S = link::LinkUrl::Scheme;
  const QString host = QString::fromStdString(url_.host);
  if (url_.scheme == S::Udp) {
    udp_ = new QUdpSocket(ctx_.get());
    QHostAddress addr;
    if (!resolve(host, addr))
      return "udp: \"" + host + "\" is not an address or a host name of this machine to bind to";
    if (!udp_->bind(addr, url_.port))
      return "udp: cannot bind " + host + ":" + QString::number(url_.port) + ": " + udp_->errorString();
    udp_->setSocketOption(QAbstractSocket::ReceiveBufferSizeSocketOption, 8 << 20);
    QObject::connect(udp_, &QUdpSocket::readyRead, ctx_.get(), [this] {
      while (udp_->hasPendingDatagrams()) {
        const QNetworkDatagram d = udp_->receiveDatagram();
        onData_(live::RecordKind::Datagram, d.data(), monotonicNs());
      }
    });
    return {};
  }
  if (url_.scheme == S::Tcp) {
    auto wire = [this](QTcpSocket* s) {
      tcp_ = s;
      tcp_->setSocketOption(QAbstractSocket::LowDelayOption, 1);
      QObject::connect(tcp_, &QTcpSocket::readyRead, ctx_.get(), [this] { readTcp(); });
      QObject::connect(tcp_, &QTcpSocket::disconnected, ctx_.get(), [this] {
        readTcp();
        onData_(live::RecordKind::EndOfStream, {}, monotonicNs());
        onClosed_("the device closed the TCP connection");
      });
      QObject::connect(tcp_, &QTcpSocket::errorOccurred, ctx_.get(), [this](QAbstractSocket::SocketError e) {
        if (e != QAbstractSocket::RemoteHostClosedError) onClosed_("tcp: " + tcp_->errorString());
      });
    };
    if (url_.listen) {
      server_ = new QTcpServer(ctx_.get());
      QHostAddress addr;
      if (!resolve(host, addr))
        return "tcp: \"" + host + "\" is not an address or a host name of this machine to listen on";
      if (!server_->listen(addr, url_.port))
        return "tcp: cannot listen on " + host + ":" + QString::number(url_.port) + ": " + server_->errorString();
      QObject::connect(server_, &QTcpServer::newConnection, ctx_.get(), [this, wire] {
        QTcpSocket* s = server_->nextPendingConnection();
        if (tcp_) {  // one device at a time
          s->abort();
          s->deleteLater();
          return;
        }
        wire(s);
        if (onConnected) onConnected();
        if (s->bytesAvailable()) readTcp();
      });
      return {};
    }
    auto* s = new QTcpSocket(ctx_.get());
    wire(s);
    s->connectToHost(host, url_.port);
    return {};
  }
  serial_ = new QSerialPort(QString::fromStdString(url_.device), ctx_.get());
  if (!serial_->open(QIODevice::ReadOnly))
    return "serial: cannot open " + serial_->portName() + ": " + serial_->errorString();
  serial_->setBaudRate(static_cast<qint32>(url_.baud));
  serial_->setDataBits(static_cast<QSerialPort::DataBits>(url_.data_bits));
  serial_->setParity(url_.parity == 'E'   ? QSerialPort::EvenParity
                     : url_.parity == 'O' ? QSerialPort::OddParity
                                          : QSerialPort::NoParity);
  serial_->setStopBits(url_.stop_bits == 2 ? QSerialPort::TwoStop : QSerialPort::OneStop);
  serial_->setFlowControl(url_.rts_cts ? QSerialPort::HardwareControl : QSerialPort::NoFlowControl);
  QObject::connect(serial_, &QSerialPort::readyRead, ctx_.get(), [this] {
    const QByteArray b = serial_->readAll();
    if (!b.isEmpty()) onData_(live::RecordKind::Stream, b, monotonicNs());
  });
  QObject::connect(serial_, &QSerialPort::errorOccurred, ctx_.get(), [this](QSerialPort::SerialPortError e) {
    if (e == QSerialPort::ResourceError) {
      onData_(live::RecordKind::EndOfStream, {}, monotonicNs());
      onClosed_("serial: " + serial_->errorString());
    }
  });
  return {};
}

void LinkReceiver::readTcp() {
  if (!tcp_) return;
  const QByteArray b = tcp_->readAll();
  if (!b.isEmpty()) onData_(live::RecordKind::Stream, b, monotonicNs());
}

QString LinkReceiver::where() const {
  if (udp_) return QString("udp://%1:%2").arg(udp_->localAddress().toString()).arg(udp_->localPort());
  if (server_)
    return QString("tcp://%1:%2?listen=1").arg(server_->serverAddress().toString()).arg(server_->serverPort());
  if (tcp_) return QString::fromStdString(url_.toString());
  if (serial_) return "serial://" + serial_->portName();
  return {};
}

}  // namespace starcal::app
