// SPDX-License-Identifier: GPL-3.0-or-later
// Star catalogue readers: BSC5 fixed columns, StarCal CSV, KStars stars.dat, the bundled file.
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <fstream>
#include <sstream>

#include "sky/catalog.h"
#include "sky/star_names.h"
#include "sky_test_util.h"

using namespace starcal::sky;
using namespace skytest;

namespace {

// HR 7001 (Vega) exactly as in bsc5.dat (public domain, CDS V/50).
const std::string kVegaBsc5 =
    "7001  3Alp LyrBD+38 3238 172167 67174 699I  11510  Alp Lyr  183333.1+384126183656.3+384701 67.44 19.24 "
    "0.03   0.00 -0.01 -0.03   A0Va               +0.202+0.286 +.123-014V      15 10.4  62.8AB   5*";

/// Vega's line with columns a..b (1-based) replaced by text (same length).
std::string patched(int a, int b, const std::string& text) {
  std::string l = kVegaBsc5;
  l.resize(197, ' ');
  Q_ASSERT(static_cast<int>(text.size()) == b - a + 1);
  l.replace(static_cast<std::size_t>(a - 1), text.size(), text);
  return l;
}

QString bsc5ErrorOf(const std::string& badLine) {
  std::istringstream in(kVegaBsc5 + "\n" + badLine + "\n");
  return inputErrorOf([&] { readBsc5(in, "test.dat"); });
}

QString csvErrorOf(const std::string& text) {
  std::istringstream in(text);
  return inputErrorOf([&] { readStarCsv(in, "my.csv"); });
}

const std::string kCsvHeader = "id,ra_deg,dec_deg,pmra_mas_yr,pmdec_mas_yr,parallax_mas,rv_km_s,vmag\n";

}  // namespace

class TestSkyCatalog : public QObject {
  Q_OBJECT
 private slots:
  void bsc5VegaLine() {
    std::istringstream in(kVegaBsc5 + "\n\n");
    const StarCatalog c = readBsc5(in, "v.dat");
    QCOMPARE(c.size(), std::size_t(1));
    const CatalogStar& s = c.stars[0];
    QCOMPARE(s.id, std::string("HR7001"));
    QCOMPARE(s.name, std::string("3 Alp Lyr"));
    QCOMPARE_LE(std::abs(s.ra / kDeg - (18 + 36 / 60.0 + 56.3 / 3600.0) * 15), 1e-12);
    QCOMPARE_LE(std::abs(s.dec / kDeg - (38 + 47 / 60.0 + 1 / 3600.0)), 1e-12);
    QCOMPARE_LE(std::abs(s.pmRa * std::cos(s.dec) / kArcsec - 0.202), 1e-12);  // dRA/dt = pmRA*cosDec / cosDec
    QCOMPARE_LE(std::abs(s.pmDec / kArcsec - 0.286), 1e-12);
    QCOMPARE(s.parallax, 0.123);
    QCOMPARE(s.rv, -14.0);
    QCOMPARE(s.vmag, 0.03);
  }

  void bsc5ShortLinesArePadded() {
    // Cut after the V magnitude: proper motion, parallax and RV are blank and read as 0.
    std::istringstream in(kVegaBsc5.substr(0, 107) + "\n");
    const StarCatalog c = readBsc5(in, "short.dat");
    QCOMPARE(c.size(), std::size_t(1));
    QCOMPARE(c.stars[0].pmRa, 0.0);
    QCOMPARE(c.stars[0].parallax, 0.0);
    QCOMPARE(c.stars[0].rv, 0.0);
    QCOMPARE(c.stars[0].vmag, 0.03);
    // Blank parallax alone.
    std::istringstream in2(patched(162, 166, "     ") + "\n");
    QCOMPARE(readBsc5(in2, "p.dat").stars[0].parallax, 0.0);
  }

  void bsc5ErrorsNameLineAndField() {
    QString e = bsc5ErrorOf(patched(80, 83, "5x.3"));
    QVERIFY2(e.contains("test.dat:2:") && e.contains("RA seconds") && e.contains("columns 80-83") &&
                 e.contains("5x.3") && e.contains("expected"),
             qPrintable(e));
    e = bsc5ErrorOf(patched(84, 84, "*"));
    QVERIFY2(e.contains("test.dat:2:") && e.contains("Dec sign") && e.contains("'+' or '-'"), qPrintable(e));
    e = bsc5ErrorOf(patched(103, 107, "     "));
    QVERIFY2(e.contains(":2:") && e.contains("V magnitude") && e.contains("columns 103-107"), qPrintable(e));
    e = bsc5ErrorOf(patched(78, 79, "61"));
    QVERIFY2(e.contains("RA minutes") && e.contains("0-59"), qPrintable(e));
    e = bsc5ErrorOf(patched(149, 154, "+0.2x2"));
    QVERIFY2(e.contains("pmRA") && e.contains("columns 149-154"), qPrintable(e));
    e = bsc5ErrorOf(patched(1, 4, "    "));
    QVERIFY2(e.contains("HR number") && e.contains("columns 1-4"), qPrintable(e));
    e = inputErrorOf([] { readBsc5("/nonexistent/bsc5.dat"); });
    QVERIFY2(e.contains("/nonexistent/bsc5.dat") && e.contains("cannot open"), qPrintable(e));
  }

  void bundledCatalogue() {
    const StarCatalog c = loadBundledCatalog(bundledPath());
    QCOMPARE(c.format, std::string("csv"));
    QCOMPARE(c.size(), std::size_t(8404));
    QVERIFY(c.faintestMagnitude() <= 6.5);
    const CatalogStar* v = c.find("HR 7001");
    QVERIFY(v);
    QCOMPARE(v->name, std::string("3 Alp Lyr"));
    QCOMPARE_LE(std::abs(v->ra / kDeg - 279.234583333), 1e-12);
    QCOMPARE_LE(std::abs(v->dec / kDeg - 38.783611111), 1e-12);
    QCOMPARE_LE(std::abs(v->pmRa * std::cos(v->dec) / kMas - 202.0), 1e-9);
    QCOMPARE_LE(std::abs(v->parallax - 0.123), 1e-15);
    QCOMPARE(c.find("hr7001"), v);
    QCOMPARE(c.find("alp lyr"), v);
    QCOMPARE(c.find("3 Alp Lyr"), v);
    QVERIFY(c.find("HR99999") == nullptr);
    const QString e = inputErrorOf([] { loadBundledCatalog("/nonexistent/bsc5.csv"); });
    QVERIFY2(e.contains("make_bsc5_csv.py"), qPrintable(e));
  }

  void bundledMatchesBsc5() {
    if (!exists(sharedBsc5Path())) QSKIP("shared/catalog/bsc5.dat not beside the source tree");
    const StarCatalog full = readBsc5(sharedBsc5Path());
    QCOMPARE(full.size(), std::size_t(9096));
    const StarCatalog bright = full.brighterThan(6.5);
    const StarCatalog bundled = loadBundledCatalog(bundledPath());
    QCOMPARE(bundled.size(), bright.size());
    double worstPos = 0.0, worstPm = 0.0;
    for (std::size_t i = 0; i < bright.size(); ++i) {
      const CatalogStar &a = bright.stars[i], &b = bundled.stars[i];
      QCOMPARE(a.id, b.id);
      QCOMPARE(a.name, b.name);
      worstPos = std::max({worstPos, std::abs(a.ra - b.ra), std::abs(a.dec - b.dec)});
      worstPm = std::max({worstPm, std::abs(a.pmRa - b.pmRa) * std::cos(a.dec), std::abs(a.pmDec - b.pmDec)});
      QCOMPARE(a.vmag, b.vmag);
      QCOMPARE_LE(std::abs(a.parallax - b.parallax), 1e-12);
      QCOMPARE(a.rv, b.rv);
    }
    QVERIFY2(worstPos < 1e-9 * kDeg, qPrintable(QString::number(worstPos / kMas) + " mas"));
    QVERIFY2(worstPm < 1e-6 * kMas, qPrintable(QString::number(worstPm / kMas) + " mas/yr"));
  }

  void properNames() {
    // Every proper-named star of the table is in the bundled catalogue under its id, with the
    // BSC name the table writes in Greek (a wrong id in the table fails here).
    const StarCatalog c = loadBundledCatalog(bundledPath());
    int named = 0;
    for (const CatalogStar& s : c.stars) {
      const std::string p = properName(s.id);
      if (p.empty()) continue;
      ++named;
      QCOMPARE(idOfProperName(p), s.id);
      QCOMPARE(QString::fromStdString(starDisplayName(s.id)), QString::fromStdString(starDisplayName(s.id, s.name)));
      QVERIFY2(s.vmag < 2.25, s.id.c_str());
      QCOMPARE(c.find(p), &s);
    }
    QCOMPARE(named, 64);
    QCOMPARE(QString::fromStdString(starDisplayName("HR7001")), QString::fromUtf8("Vega (α Lyr, HR 7001)"));
    QCOMPARE(QString::fromStdString(starDisplayName("HR5340")), QString::fromUtf8("Arcturus (α Boo, HR 5340)"));
    QCOMPARE(QString::fromStdString(starDisplayName("HR5459")), QString::fromUtf8("Rigil Kentaurus (α¹ Cen, HR 5459)"));
    QCOMPARE(QString::fromStdString(starDisplayName("HR3", "33 Psc")), QString::fromUtf8("33 Psc (HR 3)"));
    QCOMPARE(QString::fromStdString(starDisplayName("HR2")), QString::fromUtf8("HR 2"));
    QCOMPARE(QString::fromStdString(starDisplayName("KS5")), QString::fromUtf8("KS5"));
    QCOMPARE(c.find("arcturus")->id, std::string("HR5340"));
  }
  void csvReads() {
    std::istringstream in("# my stars\n\n" + kCsvHeader +
                          "  # indented comment\n"
                          "S1, 10.5, -20.25, 100, -50, 20, 12.5, 3.5\n"
                          "S2,359.999,89.9,,,,,7.25\r\n");
    const StarCatalog c = readStarCsv(in, "my.csv");
    QCOMPARE(c.size(), std::size_t(2));
    const CatalogStar& a = c.stars[0];
    QCOMPARE(a.id, std::string("S1"));
    QCOMPARE_LE(std::abs(a.ra / kDeg - 10.5), 1e-13);
    QCOMPARE_LE(std::abs(a.dec / kDeg + 20.25), 1e-13);
    QCOMPARE_LE(std::abs(a.pmRa - 100 * kMas / std::cos(a.dec)), 1e-20);
    QCOMPARE_LE(std::abs(a.pmDec + 50 * kMas), 1e-20);
    QCOMPARE_LE(std::abs(a.parallax - 0.020), 1e-15);
    QCOMPARE(a.rv, 12.5);
    QCOMPARE(a.vmag, 3.5);
    QCOMPARE(c.stars[1].pmRa, 0.0);
    QCOMPARE(c.stars[1].parallax, 0.0);
    QCOMPARE(c.stars[1].vmag, 7.25);
  }

  void csvErrorsNameLineAndField() {
    QString e = csvErrorOf("id,ra,dec\n");
    QVERIFY2(e.contains("my.csv:1:") && e.contains("header") && e.contains("ra_deg,dec_deg"), qPrintable(e));
    e = csvErrorOf("# c\n" + kCsvHeader + "S1,10,20,0,0,0,0,5\nS2,10,abc,0,0,0,0,5\n");
    QVERIFY2(e.contains("my.csv:4:") && e.contains("'dec_deg'") && e.contains("abc") && e.contains("-90..90"),
             qPrintable(e));
    e = csvErrorOf(kCsvHeader + "S1,10,95,0,0,0,0,5\n");
    QVERIFY2(e.contains("my.csv:2:") && e.contains("'dec_deg'") && e.contains("95"), qPrintable(e));
    e = csvErrorOf(kCsvHeader + "S1,360,0,0,0,0,0,5\n");
    QVERIFY2(e.contains("'ra_deg'") && e.contains("0 <= ra < 360"), qPrintable(e));
    e = csvErrorOf(kCsvHeader + "S1,10,0,0,0,0,5\n");
    QVERIFY2(e.contains("my.csv:2:") && e.contains("expected 8") && e.contains("got 7"), qPrintable(e));
    e = csvErrorOf(kCsvHeader + "S1,10,0,0,0,0,0,5\ns1,11,0,0,0,0,0,5\n");
    QVERIFY2(e.contains("my.csv:3:") && e.contains("'id'") && e.contains("earlier line"), qPrintable(e));
    e = csvErrorOf(kCsvHeader + "S1,10,0,0,0,1.5.2,0,5\n");
    QVERIFY2(e.contains("'parallax_mas'") && e.contains("1.5.2"), qPrintable(e));
    {
      std::istringstream in(kCsvHeader + "S1,10,0,0,0,-1.5,0,5\n");  // negative measured parallax -> 0
      QCOMPARE(readStarCsv(in, "n.csv").stars[0].parallax, 0.0);
    }
    e = csvErrorOf(kCsvHeader + "S1,10,0,0,0,0,0,\n");
    QVERIFY2(e.contains("'vmag'") && e.contains("V magnitude"), qPrintable(e));
    e = csvErrorOf(kCsvHeader + ",10,0,0,0,0,0,5\n");
    QVERIFY2(e.contains("'id'") && e.contains("non-empty"), qPrintable(e));
    e = csvErrorOf(kCsvHeader + "S1,10,0,1e3,0,0,0,5\n");  // exponents are not a catalogue's fixed notation
    QVERIFY2(e.contains("'pmra_mas_yr'"), qPrintable(e));
    e = csvErrorOf("# only comments\n");
    QVERIFY2(e.contains("no header"), qPrintable(e));
  }

  void csvRoundTrip() {
    const StarCatalog c = loadBundledCatalog(bundledPath());
    std::ostringstream out;
    writeStarCsv(out, c, "round trip\nsecond line");
    std::istringstream in(out.str());
    const StarCatalog back = readStarCsv(in, "rt.csv");
    QCOMPARE(back.size(), c.size());
    for (std::size_t i = 0; i < c.size(); ++i) {
      const CatalogStar &a = c.stars[i], &b = back.stars[i];
      QCOMPARE(a.id, b.id);
      QCOMPARE(a.name, b.name);
      QVERIFY(std::abs(a.ra - b.ra) < 1e-9 * kDeg && std::abs(a.dec - b.dec) < 1e-9 * kDeg);
      QVERIFY(std::abs(a.pmRa - b.pmRa) * std::cos(a.dec) < 1e-3 * kMas);
      QVERIFY(std::abs(a.parallax - b.parallax) < 1e-6);
      QCOMPARE(a.vmag, b.vmag);
    }
  }

  void kstarsFormat() {
    // Two lines written in the column layout of kstars-data's stars.dat (values: BSC5 Vega and
    // a made-up southern star), plus a comment header.
    const std::string text =
        "# comment\n"
        "#  RA        DEC      pmRA     pmDEC  plx      mag  BV SpT b? dV   vper, genetive name, long name\n"
        "183656.34 +384701.3 +000201.0+000287.500128.9 00.03-0.00A0 0            , alp Lyr, Vega\n"
        "010203.50 -451530.0 -000010.0+000005.000002.0 07.5000.50K0 0\n";
    std::istringstream in(text);
    const StarCatalog c = readKstarsStars(in, "stars.dat");
    QCOMPARE(c.size(), std::size_t(2));
    const CatalogStar& v = c.stars[0];
    QCOMPARE(v.id, std::string("KS3"));
    QCOMPARE(v.name, std::string("Vega"));
    QCOMPARE_LE(std::abs(v.ra / kDeg - (18 + 36 / 60.0 + 56.34 / 3600.0) * 15), 1e-12);
    QCOMPARE_LE(std::abs(v.dec / kDeg - (38 + 47 / 60.0 + 1.3 / 3600.0)), 1e-12);
    QCOMPARE_LE(std::abs(v.pmRa * std::cos(v.dec) / kMas - 201.0), 1e-9);
    QCOMPARE_LE(std::abs(v.pmDec / kMas - 287.5), 1e-9);
    QCOMPARE_LE(std::abs(v.parallax - 0.1289), 1e-12);
    QCOMPARE(v.vmag, 0.03);
    const CatalogStar& s = c.stars[1];
    QCOMPARE(s.id, std::string("KS4"));
    QVERIFY(s.name.empty());
    QCOMPARE_LE(std::abs(s.dec / kDeg + (45 + 15 / 60.0 + 30.0 / 3600.0)), 1e-12);
    QCOMPARE(s.vmag, 7.5);

    std::istringstream bad("183656.34 +384701.3 +0002x1.0+000287.500128.9 00.03-0.00A0 0\n");
    const QString e = inputErrorOf([&] { readKstarsStars(bad, "stars.dat"); });
    QVERIFY2(e.contains("stars.dat:1:") && e.contains("pmRA") && e.contains("columns 21-29"), qPrintable(e));
  }

  void kstarsInstalled() {
    if (!exists(kKstarsStarsPath)) QSKIP("kstars-data is not installed");
    QElapsedTimer t;
    t.start();
    const StarCatalog c = readCatalog(kKstarsStarsPath);
    qInfo("kstars stars.dat: %zu stars read in %lld ms, faintest V %.2f", c.size(), static_cast<long long>(t.elapsed()),
          c.faintestMagnitude());
    QCOMPARE(c.format, std::string("kstars"));
    QVERIFY(c.size() > 100000);
    const CatalogStar* v = c.find("Vega");
    QVERIFY(v);
    // Same star in BSC5 (both J2000 at epoch J2000): agree to BSC5's rounding (0.1 s RA, 1" Dec).
    const StarCatalog bundled = loadBundledCatalog(bundledPath());
    const CatalogStar* b = bundled.find("HR7001");
    QVERIFY(b);
    QCOMPARE_LE(std::abs(v->ra - b->ra) * std::cos(v->dec), 1.0 * kArcsec);
    QCOMPARE_LE(std::abs(v->dec - b->dec), 1.0 * kArcsec);
  }

  void readCatalogDetectsFormat() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const std::string d = dir.path().toStdString();
    auto write = [&](const std::string& name, const std::string& text) {
      std::ofstream(d + "/" + name) << text;
      return d + "/" + name;
    };
    QCOMPARE(readCatalog(write("a.txt", "# x\n" + kCsvHeader + "S1,1,2,0,0,0,0,5\n")).format, std::string("csv"));
    QCOMPARE(readCatalog(write("b.txt", kVegaBsc5 + "\n")).format, std::string("bsc5"));
    QCOMPARE(readCatalog(write("c.txt", "# x\n183656.34 +384701.3 +000201.0+000287.500128.9 00.03-0.00A0 0\n")).format,
             std::string("kstars"));
    const QString e = inputErrorOf([&] { readCatalog(write("d.txt", "hello world\n")); });
    QVERIFY2(e.contains("unknown catalogue format"), qPrintable(e));
  }
};

QTEST_GUILESS_MAIN(TestSkyCatalog)
#include "tst_sky_catalog.moc"
