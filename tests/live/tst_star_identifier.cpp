// SPDX-License-Identifier: GPL-3.0-or-later
// Unidentified spots (issue 11, item 2): lost in space and tracking over 1000 frames of the real
// sky (10x10 deg field, bundled catalogue, 1" noise, 2 false spots per frame, above 10 deg
// elevation): at least 99 % of the resolvable stars identified and none misidentified; the
// rotation Jacobian of the tracking gate against finite differences; the 1x1 deg field.
#include <QtTest>

#include <cmath>
#include <random>

#include <nlohmann/json.hpp>

#include "attitude.h"
#include "pipeline/engine_feeder.h"
#include "sky/catalog_source.h"
#include "sky/visibility.h"
#include "stars/star_identifier.h"

using namespace starcal;
using namespace starcal::live;

namespace {

constexpr double kAs = 4.84813681109536e-6;
constexpr double kD = 0.017453292519943295;

struct Frame {
  std::vector<Spot> spots;
  std::vector<int> truth;  // catalogue row per spot, -1 false spot, -2 blend
  std::vector<bool> res;   // the spot is a resolvable star
  int resolvable = 0;      // stars with no catalogue neighbour within 60"
  Mat3 C_n_s;
  double t = 0;
};

/// Separation to the nearest other catalogue star (within the magnitude limit), per row.
std::vector<double> nearestNeighbour(const sky::StarCatalog& cat, double vmax) {
  std::vector<double> nn(cat.stars.size(), 1e9);
  std::vector<std::pair<double, std::size_t>> byDec;
  std::vector<Vec3> u(cat.stars.size());
  for (std::size_t i = 0; i < cat.stars.size(); ++i) {
    const auto& s = cat.stars[i];
    u[i] = Vec3(std::cos(s.dec) * std::cos(s.ra), std::cos(s.dec) * std::sin(s.ra), std::sin(s.dec));
    if (s.vmag <= vmax) byDec.push_back({s.dec, i});
  }
  std::sort(byDec.begin(), byDec.end());
  for (std::size_t a = 0; a < byDec.size(); ++a)
    for (std::size_t b = a + 1; b < byDec.size() && byDec[b].first - byDec[a].first < 120 * kAs; ++b) {
      const double d =
          std::atan2(u[byDec[a].second].cross(u[byDec[b].second]).norm(), u[byDec[a].second].dot(u[byDec[b].second]));
      nn[byDec[a].second] = std::min(nn[byDec[a].second], d);
      nn[byDec[b].second] = std::min(nn[byDec[b].second], d);
    }
  return nn;
}

/// A frame as a spot-only tracker reports it: every catalogue star of the field, stars closer
/// than 30" to each other blended into one spot, 1" noise, two false spots.
Frame makeFrame(sky::CatalogStarSource& src, const std::vector<double>& nn, double t, const Mat3& C_n_s,
                std::mt19937_64& rng, double fieldHalfTan) {
  Frame f;
  f.t = t;
  f.C_n_s = C_n_s;
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> uf(-fieldHalfTan, fieldHalfTan), um(3.0, 7.0);
  const std::vector<sky::FieldStar> in = src.starsInField(t, C_n_s);
  std::vector<bool> done(in.size(), false);
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (done[i]) continue;
    Vec3 r = in[i].r_s;
    int truth = static_cast<int>(in[i].id - 1);
    for (std::size_t j = i + 1; j < in.size(); ++j)
      if (!done[j] && std::atan2(in[i].r_s.cross(in[j].r_s).norm(), in[i].r_s.dot(in[j].r_s)) < 30 * kAs) {
        done[j] = true;
        r = (r + in[j].r_s).normalized();
        truth = -2;
      }
    const bool resolvable = truth >= 0 && nn[static_cast<std::size_t>(in[i].id - 1)] > 60 * kAs;
    if (resolvable) ++f.resolvable;
    f.res.push_back(resolvable);
    Vec3 e1 = r.cross(Vec3::UnitX()).normalized(), e2 = r.cross(e1);
    const Vec3 u = (r + kAs * (g(rng) * e1 + g(rng) * e2)).normalized();
    f.spots.push_back({u, kAs, in[i].star->vmag + 0.2 * g(rng), 0});
    f.truth.push_back(truth);
  }
  for (int k = 0; k < 2; ++k) {
    f.spots.push_back({Vec3(uf(rng), uf(rng), 1.0).normalized(), kAs, um(rng), 0});
    f.truth.push_back(-1);
    f.res.push_back(false);
  }
  // shuffle
  for (std::size_t i = f.spots.size(); i > 1; --i) {
    const std::size_t j = std::uniform_int_distribution<std::size_t>(0, i - 1)(rng);
    std::swap(f.spots[i - 1], f.spots[j]);
    std::swap(f.truth[i - 1], f.truth[j]);
    const bool a = f.res[i - 1];
    f.res[i - 1] = f.res[j];
    f.res[j] = a;
  }
  return f;
}

Scenario skyScenario(double fieldDeg) {
  Scenario sc = Scenario::preset("sky-wide");
  sc.star.fieldX = sc.star.fieldY = fieldDeg * kD;
  return sc;
}

struct Tally {
  int frames = 0, resolvable = 0, identified = 0, wrong = 0, solved = 0;
};

void score(const Frame& f, const StarIdentifier::Result& r, Tally& t) {
  ++t.frames;
  t.resolvable += f.resolvable;
  if (r.solved) ++t.solved;
  for (std::size_t i = 0; i < f.spots.size(); ++i) {
    if (r.star[i] < 0) continue;
    if (r.star[i] != f.truth[i]) {
      ++t.wrong;
      qInfo("wrong: spot %zu truth %d identified as row %d (mag %.2f, %zu spots)", i, f.truth[i], r.star[i],
            f.spots[i].magnitude, f.spots.size());
    } else if (f.res[i])
      ++t.identified;
  }
}

}  // namespace

class TstStarIdentifier : public QObject {
  Q_OBJECT
 private slots:
  void rotationJacobianMatchesFiniteDifferences();
  void lostInSpaceAndTracking1000Frames();
  void narrowField();
  void sourceIdentifiesSpots();
};

void TstStarIdentifier::rotationJacobianMatchesFiniteDifferences() {
  // r_s(x) = C_s_m(alpha + d_alpha) C_m_n (I - [phi x]) r_n (the filter's truth model) against
  // r_pred + r_pred x (J x).
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 20; ++trial) {
    const Mat3 C_n_m = Quat(Eigen::AngleAxisd(g(rng), Vec3(g(rng), g(rng), g(rng)).normalized())).toRotationMatrix();
    const Vec3 alpha = Vec3(g(rng), g(rng), g(rng)) * 600 * kAs;
    const Vec3 r_n = Vec3(g(rng), g(rng), g(rng)).normalized();
    const auto J = starRotationJacobian(C_n_m, alpha);
    const Vec3 rp = installationDcm(alpha).transpose() * C_n_m.transpose() * r_n;
    for (int k : {int(kPhi), int(kPhi) + 1, int(kPhi) + 2, int(kAlpha), int(kAlpha) + 1, int(kAlpha) + 2}) {
      const double h = 1e-7;
      Vec3 phi = Vec3::Zero(), da = Vec3::Zero();
      if (k < kPhi + 3)
        phi[k - kPhi] = h;
      else
        da[k - kAlpha] = h;
      auto model = [&](const Vec3& ph, const Vec3& a) {
        return Vec3(installationDcm(alpha + a).transpose() * C_n_m.transpose() * (Mat3::Identity() - skew(ph)) * r_n);
      };
      const Vec3 fd = (model(phi, da) - model(-phi, -da)) / (2 * h);
      const Vec3 lin = rp.cross(J.col(k));
      QVERIFY2((fd - lin).norm() < 1e-7,
               qPrintable(QString("state %1: fd %2 vs J %3").arg(k).arg(fd.norm()).arg(lin.norm())));
    }
  }
}

void TstStarIdentifier::lostInSpaceAndTracking1000Frames() {
  const Scenario sc = skyScenario(10.0);
  StarIdentifier id(sc);
  sky::CatalogStarSource src(sky::sharedCatalog(sc.star.catalog), sky::catalogSourceConfig(sc));
  const std::vector<double> nn = nearestNeighbour(src.catalog(), sc.star.magnitudeLimit);
  std::mt19937_64 rng(20261217);
  std::uniform_real_distribution<double> uaz(0, 360), uel(17.5, 90), uroll(0, 360), ut(0, 3600);
  std::normal_distribution<double> g;
  Tally lis, trk;
  int frames = 0;
  while (frames < 1000) {
    const Mat3 C_n_s = sky::boresightAttitude(uaz(rng) * kD, uel(rng) * kD, uroll(rng) * kD);
    const double t = ut(rng);
    const Frame f = makeFrame(src, nn, t, C_n_s, rng, std::tan(5 * kD));
    if (f.spots.size() < 2 + 3) continue;  // fewer than 3 stars: nothing to identify a pattern from
    ++frames;
    score(f, id.lostInSpace(FrameTime{t, std::nullopt}, f.spots), lis);
    // Tracking: the estimate 30" off, with that covariance.
    AttitudePrior p;
    const Vec3 err = Vec3(g(rng), g(rng), g(rng)) * 30 * kAs;
    p.C_n_s = C_n_s * Quat(Eigen::AngleAxisd(err.norm(), err.normalized())).toRotationMatrix();
    p.P_delta = Mat3::Identity() * (30 * kAs) * (30 * kAs);
    score(f, id.identify(FrameTime{t, std::nullopt}, f.spots, &p), trk);
  }
  const double rl = double(lis.identified) / lis.resolvable, rt = double(trk.identified) / trk.resolvable;
  qInfo("lost in space: %d frames, %d solved, %d of %d resolvable stars identified (%.2f %%), %d misidentified",
        lis.frames, lis.solved, lis.identified, lis.resolvable, 100 * rl, lis.wrong);
  qInfo("tracking (30\" off): %d of %d identified (%.2f %%), %d misidentified; counters: %s", trk.identified,
        trk.resolvable, 100 * rt, trk.wrong, id.toJson().dump().c_str());
  qInfo("index: %zu pairs", id.indexPairs());
  QCOMPARE(lis.wrong, 0);
  QCOMPARE(trk.wrong, 0);
  QVERIFY2(rl >= 0.99, "lost in space identified fewer than 99 % of the resolvable stars");
  QVERIFY2(rt >= 0.99, "tracking identified fewer than 99 % of the resolvable stars");
  const auto& c = id.counters();
  QCOMPARE(c.identified + c.unmatched + c.ambiguous + c.rejected, c.spots);
}

void TstStarIdentifier::narrowField() {
  // 1x1 deg: about 0.2 catalogue stars per field. Lost in space needs 4 stars (never there);
  // tracking identifies the star that is there when the estimate is good.
  const Scenario sc = skyScenario(1.0);
  StarIdentifier id(sc);
  sky::CatalogStarSource src(sky::sharedCatalog(sc.star.catalog), sky::catalogSourceConfig(sc));
  const std::vector<double> nn = nearestNeighbour(src.catalog(), sc.star.magnitudeLimit);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> ut(0, 3600);
  Tally lis, trk;
  // Pointed at catalogue stars (as the sky-narrow plan does): az/el of random stars above 20 deg.
  const sky::ObservingContext ctx = src.contextAt(0.0);
  int frames = 0;
  for (std::size_t k = 0; k < src.catalog().stars.size() && frames < 300; k += 7) {
    const auto& s = src.catalog().stars[k];
    if (s.vmag > sc.star.magnitudeLimit) continue;
    const sky::ObservedPlace p = ctx.observe(s);
    if (p.elevation < 20 * kD) continue;
    const Mat3 C_n_s = sky::boresightAttitude(p.azimuth + 0.1 * kD, p.elevation - 0.1 * kD, 0.3);
    const Frame f = makeFrame(src, nn, 0.0, C_n_s, rng, std::tan(0.5 * kD));
    ++frames;
    score(f, id.lostInSpace(FrameTime{0.0, std::nullopt}, f.spots), lis);
    AttitudePrior pr;
    pr.C_n_s = C_n_s * Quat(Eigen::AngleAxisd(20 * kAs, Vec3::UnitX())).toRotationMatrix();
    pr.P_delta = Mat3::Identity() * (20 * kAs) * (20 * kAs);
    score(f, id.identify(FrameTime{0.0, std::nullopt}, f.spots, &pr), trk);
  }
  qInfo(
      "1x1 deg: %d frames, %d resolvable stars; lost in space solved %d, identified %d; tracking (20\") identified %d, "
      "%d wrong",
      frames, lis.resolvable, lis.solved, lis.identified, trk.identified, trk.wrong);
  QCOMPARE(lis.wrong, 0);
  QCOMPARE(trk.wrong, 0);
  QVERIFY(trk.identified >= 0.95 * trk.resolvable);
}

void TstStarIdentifier::sourceIdentifiesSpots() {
  // A star event with spots only, identified on the source side as LiveSession does it: before
  // alignment (the feeder has no attitude prior yet) lost in space; the counters count them.
  const Scenario sc = skyScenario(10.0);
  auto feeder = EngineFeeder::receiver(sc);
  QVERIFY(!feeder->attitudePrior());
  SpotIdentification spots(sc, sky::SkyClock(sc.epochUtc), {}, feeder.get());
  sky::CatalogStarSource src(sky::sharedCatalog(sc.star.catalog), sky::catalogSourceConfig(sc));
  const std::vector<double> nn = nearestNeighbour(src.catalog(), sc.star.magnitudeLimit);
  std::mt19937_64 rng(3);
  const Frame f = makeFrame(src, nn, 10.0, sky::boresightAttitude(0.3, 80 * kD, 0.0), rng, std::tan(5 * kD));
  StarEvent ev;
  ev.frame.t = 10.0;
  ev.spots = f.spots;
  spots.identify(ev);
  QCOMPARE(ev.spots.size(), f.spots.size());  // what the tracker saw stays (a frame of spots is not empty)
  QVERIFY(ev.frame.stars.size() >= static_cast<std::size_t>(f.resolvable));
  QVERIFY(spots.identifier());
  const auto& c = spots.identifier()->counters();
  QCOMPARE(c.frames, 1u);
  QCOMPARE(c.lost_in_space_solved, 1u);
  QVERIFY(c.identified >= static_cast<std::uint64_t>(f.resolvable));
}

QTEST_GUILESS_MAIN(TstStarIdentifier)
#include "tst_star_identifier.moc"
