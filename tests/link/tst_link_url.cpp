// SPDX-License-Identifier: GPL-3.0-or-later
// Link addresses: udp://HOST:PORT, tcp://HOST:PORT[?listen=1], serial:///dev/tty...?baud=N.
#include <QtTest>

#include "error.h"
#include "link/link_url.h"

using namespace starcal;
using namespace starcal::link;

class TstLinkUrl : public QObject {
  Q_OBJECT
 private slots:
  void udpAndTcp() {
    LinkUrl u = parseLinkUrl("udp://192.168.1.20:5600");
    QVERIFY(u.scheme == LinkUrl::Scheme::Udp);
    QCOMPARE(QString::fromStdString(u.host), QString("192.168.1.20"));
    QCOMPARE(u.port, std::uint16_t(5600));
    QVERIFY(!u.listen);
    u = parseLinkUrl("udp://:5600");  // listeners bind to localhost unless asked otherwise
    QCOMPARE(QString::fromStdString(u.host), QString("127.0.0.1"));
    u = parseLinkUrl("udp://0.0.0.0:5600");
    QCOMPARE(QString::fromStdString(u.host), QString("0.0.0.0"));
    u = parseLinkUrl("tcp://imu-rig.local:4000");
    QVERIFY(u.scheme == LinkUrl::Scheme::Tcp && !u.listen);
    QCOMPARE(QString::fromStdString(u.host), QString("imu-rig.local"));
    u = parseLinkUrl("tcp://:4000?listen=1");
    QVERIFY(u.listen);
    QCOMPARE(QString::fromStdString(u.host), QString("127.0.0.1"));
    u = parseLinkUrl("tcp://[::1]:4000?listen");
    QVERIFY(u.listen);
    QCOMPARE(QString::fromStdString(u.host), QString("::1"));
    QCOMPARE(QString::fromStdString(u.toString()), QString("tcp://[::1]:4000?listen=1"));
    QCOMPARE(parseLinkUrl("udp://127.0.0.1:0").port, std::uint16_t(0));
  }
  void serial() {
    LinkUrl u = parseLinkUrl("serial:///dev/ttyUSB0?baud=921600");
    QVERIFY(u.scheme == LinkUrl::Scheme::Serial);
    QCOMPARE(QString::fromStdString(u.device), QString("/dev/ttyUSB0"));
    QCOMPARE(u.baud, 921600u);
    QVERIFY(u.data_bits == 8 && u.parity == 'N' && u.stop_bits == 1 && !u.rts_cts);
    u = parseLinkUrl("serial:///dev/ttyS1?baud=115200&parity=even&stop=2&data=7&flow=rtscts");
    QVERIFY(u.baud == 115200 && u.parity == 'E' && u.stop_bits == 2 && u.data_bits == 7 && u.rts_cts);
    QVERIFY(parseLinkUrl(u.toString()) == u);
    u = parseLinkUrl("serial://COM3");
    QCOMPARE(QString::fromStdString(u.device), QString("COM3"));
    QCOMPARE(u.baud, 921600u);
  }
  void roundTrips() {
    for (const char* s :
         {"udp://127.0.0.1:5600", "udp://[fe80::1]:1", "tcp://10.0.0.2:65535", "tcp://0.0.0.0:4000?listen=1",
          "serial:///dev/ttyUSB0?baud=921600", "serial:///dev/ttyACM0?baud=9600&parity=odd"}) {
      const LinkUrl u = parseLinkUrl(s);
      QCOMPARE(QString::fromStdString(u.toString()), QString(s));
    }
  }
  void errorsNameTheProblem() {
    const std::pair<const char*, const char*> bad[] = {
        {"udp:/x:1", "no scheme"},
        {"http://a:1", "unknown scheme"},
        {"udp://host", "missing ':PORT'"},
        {"udp://host:65536", "port"},
        {"udp://host:-1", "port"},
        {"udp://host:", "port"},
        {"udp://::1:5000", "brackets"},
        {"udp://[::1:5000", "unclosed"},
        {"udp://h:1?listen=1", "unknown option 'listen'"},
        {"tcp://h:1?listen=yes", "listen"},
        {"tcp://h:1?baud=9600", "unknown option 'baud'"},
        {"serial://", "no serial device"},
        {"serial:///dev/ttyS0?baud=0", "baud"},
        {"serial:///dev/ttyS0?baud=fast", "baud"},
        {"serial:///dev/ttyS0?parity=mark", "parity"},
        {"serial:///dev/ttyS0?stop=3", "stop"},
        {"serial:///dev/ttyS0?data=9", "data"},
        {"serial:///dev/ttyS0?bud=9600", "unknown option 'bud'"},
    };
    for (const auto& [text, why] : bad) {
      try {
        parseLinkUrl(text);
        QFAIL(qPrintable(QString("accepted %1").arg(text)));
      } catch (const InputError& e) {
        const QString msg = e.what();
        QVERIFY2(msg.contains(why) && msg.contains(text), qPrintable(msg));
      }
    }
  }
};

QTEST_GUILESS_MAIN(TstLinkUrl)
#include "tst_link_url.moc"
