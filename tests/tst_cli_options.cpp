// SPDX-License-Identifier: GPL-3.0-or-later
// starcal-cli options declared once (issue 13, app/cli_options.h): the test walks the
// declarations, so an option added there is covered here without touching this file. For every
// command: `CMD --help` lists every declared option and exits 0; each number option refuses a
// value beyond either end of its range, a non-number and nan with exit 2 naming the option;
// an undeclared option is refused.
#include <QProcess>
#include <QtTest>

#include <cmath>

#include "cli_options.h"

using namespace starcal::cli;

namespace {
struct Out {
  int code = -1;
  QString out, err;
};
Out cli(const QStringList& args) {
  QProcess p;
  p.start(QStringLiteral(STARCAL_BINARY_DIR "/app/starcal-cli"), args);
  p.waitForFinished(120000);
  return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, QString::fromUtf8(p.readAllStandardOutput()),
          QString::fromUtf8(p.readAllStandardError())};
}
QString q(const std::string& s) { return QString::fromStdString(s); }
}  // namespace

class TstCliOptions : public QObject {
  Q_OBJECT
 private slots:
  void helpListsEveryOption() {
    for (const CommandSpec& c : allCommands()) {
      const Out o = cli({q(c.name), "--help"});
      QVERIFY2(o.code == 0, qPrintable(q(c.name) + ": " + o.err));
      for (const OptionSpec& s : c.options) {
        QVERIFY2(o.out.contains(q("  " + s.name + (s.metavar.empty() ? "" : " " + s.metavar))),
                 qPrintable(q(c.name + " --help lacks " + s.name + ":\n") + o.out));
        if (!s.dflt.empty()) QVERIFY2(o.out.contains(q("default " + s.dflt)), qPrintable(q(c.name + " " + s.name)));
      }
    }
  }

  void rangesAndKindsFromTheDeclaration() {
    int tried = 0;
    for (const CommandSpec& c : allCommands()) {
      for (const OptionSpec& s : c.options) {
        if (s.kind != OptionSpec::Kind::Integer && s.kind != OptionSpec::Kind::Real) continue;
        QStringList bad = {"x", "1x"};
        if (s.kind == OptionSpec::Kind::Real)
          bad << "nan"
              << "inf";
        if (s.kind == OptionSpec::Kind::Integer) bad << "2.5";
        const double span = std::isfinite(s.hi - s.lo) ? std::max(1.0, s.hi - s.lo) : 1.0;
        if (std::isfinite(s.hi)) bad << QString::number(s.hi + span, 'g', 17);
        if (std::isfinite(s.lo)) bad << QString::number(s.lo - span, 'g', 17);
        for (const QString& v : bad) {
          const Out o = cli({q(c.name), q(s.name), v});
          QVERIFY2(o.code == 2 && o.err.contains(q(s.name + ": expected")),
                   qPrintable(q(c.name + " " + s.name + " ") + v + ": exit " + QString::number(o.code) + ", " + o.err));
          ++tried;
        }
      }
      const Out u = cli({q(c.name), "--no-such-option"});
      QVERIFY2(u.code == 2 && u.err.contains("unknown option --no-such-option"), qPrintable(q(c.name) + u.err));
    }
    qInfo("%d bad option values refused", tried);
    QVERIFY(tried > 40);
  }
};

QTEST_GUILESS_MAIN(TstCliOptions)
#include "tst_cli_options.moc"
