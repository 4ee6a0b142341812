// SPDX-License-Identifier: GPL-3.0-or-later
// Options declared once (issue 13, app/cli_options.h, app/cli_sky_options.h,
// app/live/simdevice_options.h): the test walks the declarations, so an option added there is
// covered here without touching this file. For every starcal-cli command and for
// starcal-simdevice: `--help` lists every declared option (and each number of a LON,LAT,H-like
// option with its range) and exits 0; each number option refuses a value beyond either end of
// its range, a non-number, nan and inf, naming the option (exit 2; a physical value of the sky
// command out of its range is bad input, exit 3, as it always was); a list option refuses a wrong
// count and a bad number at each position; an undeclared option is refused. The program's usage
// names every declared command with its one-line summary.
#include <QProcess>
#include <QRegularExpression>
#include <QtTest>

#include <cmath>

#include "cli/cli_options.h"
#include "live/simdevice_options.h"

using namespace starcal::cli;

namespace {
struct Out {
  int code = -1;
  QString out, err;
};
Out exec(const QString& bin, const QStringList& args) {
  QProcess p;
  p.start(bin, args);
  p.waitForFinished(120000);
  return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, QString::fromUtf8(p.readAllStandardOutput()),
          QString::fromUtf8(p.readAllStandardError())};
}
QString q(const std::string& s) { return QString::fromStdString(s); }

/// A program (or a starcal-cli command) and its declaration.
struct Prog {
  QString bin;
  QStringList prefix;  ///< the command word, if any
  CommandSpec spec;
  Out run(const QStringList& args) const { return exec(bin, prefix + args); }
  QString label() const { return prefix.isEmpty() ? q(spec.name) : "starcal-cli " + prefix.front(); }
};
std::vector<Prog> programs() {
  std::vector<Prog> out;
  for (const CommandSpec& c : allCommands())
    out.push_back({QStringLiteral(STARCAL_BINARY_DIR "/app/starcal-cli"), {q(c.name)}, c});
  out.push_back({QStringLiteral(STARCAL_BINARY_DIR "/app/starcal-simdevice"), {}, simDeviceCommand()});
  return out;
}

QString number(double x) { return QString::number(x, 'g', 17); }
/// A value inside the range of number option p.
double inside(const OptionSpec& p) {
  const bool lo = std::isfinite(p.lo), hi = std::isfinite(p.hi);
  if (lo && hi) return 0.5 * (p.lo + p.hi);
  if (lo) return p.lo + 1;
  if (hi) return p.hi - 1;
  return 0;
}
}  // namespace

class TstCliOptions : public QObject {
  Q_OBJECT
 private slots:
  // A command whose usage names an argument (replay FILE, noise FILE, montecarlo merge
  // SHARD.json...) takes it: the stray-argument check of issue 23 came after them and refused
  // `noise FILE` and `montecarlo merge` (maxPositional 0) until this test.
  void commandsTakeTheArgumentsTheirUsageNames() {
    std::vector<CommandSpec> cs = allCommands();
    cs.push_back(monteCarloMergeCommand());
    int named = 0;
    for (const CommandSpec& c : cs) {
      const std::string head = "usage: starcal-cli " + c.name + " ";
      QVERIFY2(c.usage.rfind(head, 0) == 0 || c.usage == "usage: starcal-cli " + c.name, c.usage.c_str());
      if (c.usage.size() <= head.size()) continue;
      const char first = c.usage[head.size()];
      const bool takesArgument = first >= 'A' && first <= 'Z';
      if (!takesArgument) {
        QVERIFY2(c.maxPositional == 0, c.name.c_str());
        continue;
      }
      ++named;
      QVERIFY2(c.maxPositional >= 1, c.name.c_str());
      try {
        (void)argsFor(c, {"an-argument"});
      } catch (const std::exception& e) {
        QFAIL(qPrintable(QString::fromStdString(c.name + ": " + e.what())));
      }
    }
    QCOMPARE(named, 3);  // replay, noise, montecarlo merge
  }
  void helpListsEveryOption() {
    for (const Prog& p : programs()) {
      const Out o = p.run({"--help"});
      QVERIFY2(o.code == 0, qPrintable(p.label() + ": " + o.err));
      QVERIFY2(o.out.startsWith(q(p.spec.usage)), qPrintable(p.label() + ":\n" + o.out));
      for (const OptionSpec& s : p.spec.options) {
        QVERIFY2(o.out.contains(q("  " + s.name + (s.metavar.empty() ? "" : " " + s.metavar))),
                 qPrintable(p.label() + " --help lacks " + q(s.name) + ":\n" + o.out));
        if (!s.dflt.empty()) QVERIFY2(o.out.contains(q("default " + s.dflt)), qPrintable(p.label() + " " + q(s.name)));
        for (const OptionSpec& part : s.parts)
          QVERIFY2(o.out.contains(q(part.expectedText())), qPrintable(p.label() + " " + q(s.name + " " + part.name)));
      }
      qInfo("%s: %d options declared", qPrintable(p.label()), static_cast<int>(p.spec.options.size()));
    }
  }

  void rangesAndKindsFromTheDeclaration() {
    int tried = 0, usage = 0, badInput = 0;
    for (const Prog& p : programs()) {
      const int before = tried;
      // What a bad value must give: the exit code, and the option named in the message.
      auto refused = [&](const OptionSpec& s, const QString& v, int code) {
        const Out o = p.run({q(s.name), v});
        QVERIFY2(o.code == code && o.err.contains(q(s.name + ": expected")),
                 qPrintable(p.label() + " " + q(s.name) + " " + v + ": exit " + QString::number(o.code) + " (want " +
                            QString::number(code) + "), " + o.err));
        ++tried;
        ++(code == 2 ? usage : badInput);
      };
      for (const OptionSpec& s : p.spec.options) {
        const int outOfRange = s.rangeIsBadInput ? 3 : 2;
        if (s.kind == OptionSpec::Kind::Integer || s.kind == OptionSpec::Kind::Real) {
          QStringList bad = {"x", "1x", "nan", "inf", "-inf", "1e309"};
          if (s.kind == OptionSpec::Kind::Integer) bad << "2.5";
          for (const QString& v : bad) refused(s, v, 2);
          const double span = std::isfinite(s.hi - s.lo) ? std::max(1.0, s.hi - s.lo) : 1.0;
          // Integers beyond long long are not integers to the parser: usage errors either way.
          const int big = s.kind == OptionSpec::Kind::Integer && s.hi + span > 9e18 ? 2 : outOfRange;
          if (std::isfinite(s.hi)) refused(s, number(s.hi + span), big);
          if (std::isfinite(s.lo)) refused(s, number(s.lo - span), outOfRange);
          if (std::isfinite(s.hi) && s.hiOpen) refused(s, number(s.hi), outOfRange);
          if (std::isfinite(s.lo) && s.loOpen) refused(s, number(s.lo), outOfRange);
        }
        if (s.kind == OptionSpec::Kind::Reals) {
          const std::size_t n = s.parts.size();
          auto list = [&](std::size_t k, const QString& v) {
            QStringList items;
            for (std::size_t j = 0; j < n; ++j) items << (j == k ? v : number(inside(s.parts[j])));
            return items.join(',');
          };
          QStringList fewer, more;
          for (std::size_t j = 0; j < n; ++j) more << number(inside(s.parts[j]));
          fewer = more.mid(1);
          more << "0";
          for (const QString& v : {fewer.join(','), more.join(','), QString(), more.join(',') + ","}) refused(s, v, 2);
          for (std::size_t k = 0; k < n; ++k) {
            const OptionSpec& part = s.parts[k];
            for (const QString& v : {QString("nan"), QString("inf"), QString("x"), QString()})
              refused(s, list(k, v), 2);
            const double span = std::isfinite(part.hi - part.lo) ? std::max(1.0, part.hi - part.lo) : 1.0;
            if (std::isfinite(part.hi)) refused(s, list(k, number(part.hi + span)), outOfRange);
            if (std::isfinite(part.lo)) refused(s, list(k, number(part.lo - span)), outOfRange);
            if (std::isfinite(part.hi) && part.hiOpen) refused(s, list(k, number(part.hi)), outOfRange);
            if (std::isfinite(part.lo) && part.loOpen) refused(s, list(k, number(part.lo)), outOfRange);
          }
        }
      }
      const Out u = p.run({"--no-such-option"});
      QVERIFY2(u.code == 2 && u.err.contains("unknown option --no-such-option"), qPrintable(p.label() + u.err));
      // The usage shown is the command's own, not the program's list of commands.
      QVERIFY2(u.err.contains(q(p.spec.usage)) && !u.err.contains("commands:"), qPrintable(p.label() + u.err));
      ++tried;
      ++usage;
      qInfo("%s: %d bad values", qPrintable(p.label()), tried - before);
    }
    qInfo("%d bad option values refused naming the option: %d usage errors (exit 2), %d bad input (exit 3)", tried,
          usage, badInput);
    QVERIFY(tried > 300);
  }

  void programUsageNamesEveryCommand() {
    const QString bin = QStringLiteral(STARCAL_BINARY_DIR "/app/starcal-cli");
    const Out none = exec(bin, {}), help = exec(bin, {"--help"});
    QCOMPARE(none.code, 2);
    QCOMPARE(help.code, 0);
    QCOMPARE(none.err, help.out);
    for (const CommandSpec& c : allCommands()) {
      QVERIFY(!c.summary.empty());
      const QRegularExpression line(
          "^  " + QRegularExpression::escape(q(c.name)) + " +" + QRegularExpression::escape(q(c.summary)) + "$",
          QRegularExpression::MultilineOption);
      QVERIFY2(line.match(help.out).hasMatch(), qPrintable(q(c.name) + " missing from:\n" + help.out));
    }
    const Out bad = exec(bin, {"no-such-command"});
    QVERIFY2(bad.code == 2 && bad.err.contains("unknown command \"no-such-command\""), qPrintable(bad.err));
  }

  void everyOptionIsUsed() {
    // import writes a recording and judges nothing: no --target (issue 22; calibrate has it).
    const QString bin = QStringLiteral(STARCAL_BINARY_DIR "/app/starcal-cli");
    const Out imp = exec(bin, {"import", "--help"}), cal = exec(bin, {"calibrate", "--help"});
    QVERIFY2(!imp.out.contains("--target"), qPrintable(imp.out));
    QVERIFY2(cal.out.contains("  --target NAME=VALUE,..."), qPrintable(cal.out));
    const Out t = exec(bin, {"import", "--imu", "a", "--stars", "b", "--preset", "paper-group1", "--out", "c.scr",
                             "--target", "alpha_z=1"});
    QVERIFY2(t.code == 2 && t.err.contains("--target"), qPrintable(t.err));
  }
};

QTEST_GUILESS_MAIN(TstCliOptions)
#include "tst_cli_options.moc"
