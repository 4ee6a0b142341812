// SPDX-License-Identifier: GPL-3.0-or-later
#include "stars/star_identifier.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include <erfa.h>
#include <Eigen/Eigenvalues>
#include <nlohmann/json.hpp>

#include "alignment.h"
#include "sky/catalog_source.h"
#include "sky/visibility.h"

namespace starcal::live {

using nlohmann::json;

namespace {
double angleBetween(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

}  // namespace

Eigen::Matrix<double, 3, kNumStates> starRotationJacobian(const Mat3& C_n_m, const Vec3& alpha) {
  const Mat3 C_m_s = installationDcm(alpha);
  Eigen::Matrix<double, 3, kNumStates> J = Eigen::Matrix<double, 3, kNumStates>::Zero();
  J.block<3, 3>(0, kPhi) = (C_n_m * C_m_s).transpose();
  const double h = 1e-6;
  for (int j = 0; j < 3; ++j) {
    Vec3 ap = alpha, am = alpha;
    ap[j] += h;
    am[j] -= h;
    const Mat3 D = (installationDcm(ap).transpose() - installationDcm(am).transpose()) * C_m_s / (2.0 * h);
    J.col(kAlpha + j) = -Vec3(D(2, 1), D(0, 2), D(1, 0));
  }
  return J;
}

StarIdentifier::StarIdentifier(const Scenario& sc, IdentifierOptions opt)
    : StarIdentifier(sc, sky::SkyClock(sc.epochUtc), opt) {}

StarIdentifier::StarIdentifier(const Scenario& sc, const sky::SkyClock& clock, IdentifierOptions opt)
    : sc_(sc), opt_(opt), clock_(clock) {
  Scenario c = sc;
  c.star.mode = StarMode::Catalog;
  sky::CatalogSourceConfig cfg = sky::catalogSourceConfig(c);
  // The predicted field is wider than the sensor's: stars the estimate puts just outside.
  cfg.field.width = std::min(cfg.field.width + 2.0 * opt_.fieldMargin, 170.0 * 0.017453292519943295);
  cfg.field.height = std::min(cfg.field.height + 2.0 * opt_.fieldMargin, 170.0 * 0.017453292519943295);
  sky_ = std::make_unique<sky::CatalogStarSource>(sky::sharedCatalog(c.star.catalog), cfg);
  maxSep_ = std::hypot(sc.star.fieldX, sc.star.fieldY) * 1.02;
}

StarIdentifier::~StarIdentifier() = default;

double StarIdentifier::spotSigma(const Spot& s) const {
  if (s.sigma > 0) return s.sigma;
  if (sc_.filter.starNoise) return *sc_.filter.starNoise;
  return opt_.fallbackSigma;
}

void StarIdentifier::buildIndex() {
  indexBuilt_ = true;
  const sky::StarCatalog& cat = sky_->catalog();
  for (std::size_t i = 0; i < cat.stars.size(); ++i) {
    const sky::CatalogStar& s = cat.stars[i];
    if (s.vmag > sc_.star.magnitudeLimit) continue;
    cat_.push_back(Vec3(std::cos(s.dec) * std::cos(s.ra), std::cos(s.dec) * std::sin(s.ra), std::sin(s.dec)));
    catRow_.push_back(static_cast<std::uint32_t>(i));
  }
  // Pairs closer than the field diagonal: sorted by declination, each star against the stars
  // within maxSep in declination.
  std::vector<std::uint32_t> byDec(cat_.size());
  std::iota(byDec.begin(), byDec.end(), 0u);
  std::sort(byDec.begin(), byDec.end(), [&](std::uint32_t a, std::uint32_t b) { return cat_[a].z() < cat_[b].z(); });
  std::vector<double> dec(cat_.size());
  for (std::size_t k = 0; k < byDec.size(); ++k) dec[k] = std::asin(std::clamp(cat_[byDec[k]].z(), -1.0, 1.0));
  const double cosMax = std::cos(maxSep_);
  struct P {
    double a;
    std::uint32_t i, j;
  };
  std::vector<P> pairs;
  for (std::size_t k = 0; k < byDec.size(); ++k) {
    for (std::size_t m = k + 1; m < byDec.size() && dec[m] - dec[k] <= maxSep_; ++m) {
      const Vec3& a = cat_[byDec[k]];
      const Vec3& b = cat_[byDec[m]];
      if (a.dot(b) < cosMax) continue;
      pairs.push_back({angleBetween(a, b), byDec[k], byDec[m]});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const P& x, const P& y) { return x.a < y.a; });
  pairAngle_.reserve(pairs.size());
  pairA_.reserve(pairs.size());
  pairB_.reserve(pairs.size());
  for (const P& p : pairs) {
    pairAngle_.push_back(p.a);
    pairA_.push_back(p.i);
    pairB_.push_back(p.j);
  }
}

std::size_t StarIdentifier::indexPairs() {
  if (!indexBuilt_) buildIndex();
  return pairAngle_.size();
}

int StarIdentifier::matchTight(double t, const std::vector<Spot>& spots, const Mat3& C_n_s, Result& r,
                               std::vector<int>* rejected) {
  // Every predicted star against every spot, within the spot's tight gate; unique both ways.
  const std::vector<sky::FieldStar> field = sky_->starsInField(t, C_n_s);
  const Mat3 C_s_n = C_n_s.transpose();
  const std::size_t n = spots.size();
  std::vector<int> best(n, -1), count(n, 0);
  std::vector<int> claims(field.size(), 0);
  for (std::size_t i = 0; i < n; ++i) {
    const double gate = opt_.tightGateSigma * spotSigma(spots[i]) * std::sqrt(2.0) + opt_.tightGateFloor;
    int near = 0;
    for (std::size_t j = 0; j < field.size(); ++j) {
      const double d = angleBetween(spots[i].u_s, C_s_n * field[j].r_n);
      if (d < opt_.blendFactor * gate) ++near;
      if (d < gate) {
        ++count[i];
        ++claims[j];
        best[i] = static_cast<int>(j);
      }
    }
    // A second star near the gate: the spot may be their blend, its centroid anywhere between.
    if (count[i] == 1 && near > 1) count[i] = 2;
  }
  r.star.assign(n, -1);
  r.stars.clear();
  int matched = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (count[i] != 1 || claims[static_cast<std::size_t>(best[i])] != 1) {
      if (rejected && count[i] > 1) (*rejected)[i] = 2;  // ambiguous
      continue;
    }
    const sky::FieldStar& f = field[static_cast<std::size_t>(best[i])];
    r.star[i] = static_cast<int>(f.id - 1);
    StarMeasurement m;
    m.id = f.id;
    m.r_s = spots[i].u_s;
    m.r_n = f.r_n;
    m.sigmaX = m.sigmaY = spotSigma(spots[i]);
    r.stars.push_back(m);
    ++matched;
  }
  return matched;
}

StarIdentifier::Result StarIdentifier::track(double t, const std::vector<Spot>& spots, const AttitudePrior& prior,
                                             int& ambiguous, int& rejected) {
  Result r;
  const std::size_t n = spots.size();
  const std::vector<sky::FieldStar> field = sky_->starsInField(t, prior.C_n_s);
  const Mat3 C_s_n = prior.C_n_s.transpose();
  // Wide gate: chi-square of the 2-D residual with S = E [r x] P_delta [r x]^T E^T + sigma^2 I.
  std::vector<std::vector<int>> cand(n);
  std::vector<int> claims(field.size(), 0);
  const double g2 = opt_.trackGateSigma * opt_.trackGateSigma;
  for (std::size_t j = 0; j < field.size(); ++j) {
    const Vec3 rp = C_s_n * field[j].r_n;
    const Eigen::Matrix<double, 2, 3> E = tangentBasis(rp);
    const Mat3 X = skew(rp);
    const Eigen::Matrix2d Sa = E * X * prior.P_delta * X.transpose() * E.transpose();
    for (std::size_t i = 0; i < n; ++i) {
      const double s = spotSigma(spots[i]);
      const Eigen::Matrix2d S = Sa + Eigen::Matrix2d::Identity() * (s * s);
      const Eigen::Vector2d d = E * (spots[i].u_s - rp);
      if (spots[i].u_s.dot(rp) <= 0) continue;
      if (d.dot(S.ldlt().solve(d)) < g2) {
        cand[i].push_back(static_cast<int>(j));
        ++claims[j];
      }
    }
  }
  std::vector<Vec3> b, rr;
  std::vector<double> w;
  std::vector<int> used;
  for (std::size_t i = 0; i < n; ++i) {
    if (cand[i].size() != 1 || claims[static_cast<std::size_t>(cand[i][0])] != 1) continue;
    b.push_back(spots[i].u_s);
    rr.push_back(field[static_cast<std::size_t>(cand[i][0])].r_n);
    const double s = spotSigma(spots[i]);
    w.push_back(1.0 / (s * s));
    used.push_back(static_cast<int>(i));
  }
  Mat3 C = prior.C_n_s;
  // The unique matches fix the frame's rotation; a wrong one among them shows as the largest
  // residual and is dropped until all agree within the tight gate (at least 2 left).
  while (b.size() >= 2) {
    C = wahba(b, rr, w);
    std::size_t worst = 0;
    double worstRatio = 0.0;
    for (std::size_t k = 0; k < b.size(); ++k) {
      const double gate = opt_.tightGateSigma * std::sqrt(1.0 / w[k]) * std::sqrt(2.0) + opt_.tightGateFloor;
      const double ratio = angleBetween(b[k], C.transpose() * rr[k]) / gate;
      if (ratio > worstRatio) {
        worstRatio = ratio;
        worst = k;
      }
    }
    if (worstRatio <= 1.0) break;
    b.erase(b.begin() + static_cast<long>(worst));
    rr.erase(rr.begin() + static_cast<long>(worst));
    w.erase(w.begin() + static_cast<long>(worst));
    used.erase(used.begin() + static_cast<long>(worst));
  }
  std::vector<int> flag(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    if (cand[i].size() > 1)
      flag[i] = 2;
    else if (cand[i].size() == 1)
      flag[i] = 1;  // tentative
  if (b.size() >= 2) {
    r.solved = true;
    r.C_n_s = C;
    std::vector<int> tight(n, 0);
    matchTight(t, spots, C, r, &tight);
    for (std::size_t i = 0; i < n; ++i)
      if (tight[i] == 2) flag[i] = 2;  // a blend, or two stars within the tight gate
  } else if (b.size() == 1) {
    // One unique match: no rotation fit; kept when it is unique within the wide gate and no
    // other catalogue star is near enough to blend with it.
    r.solved = false;
    r.star.assign(n, -1);
    const std::size_t i = static_cast<std::size_t>(used[0]);
    const sky::FieldStar& f = field[static_cast<std::size_t>(cand[i][0])];
    const double blend =
        opt_.blendFactor * (opt_.tightGateSigma * spotSigma(spots[i]) * std::sqrt(2.0) + opt_.tightGateFloor);
    bool alone = true;
    for (const sky::FieldStar& o : field)
      if (&o != &f && angleBetween(o.r_n, f.r_n) < blend) alone = false;
    if (alone) {
      r.star[i] = static_cast<int>(f.id - 1);
      StarMeasurement m;
      m.id = f.id;
      m.r_s = spots[i].u_s;
      m.r_n = f.r_n;
      m.sigmaX = m.sigmaY = spotSigma(spots[i]);
      r.stars.push_back(m);
    } else {
      flag[i] = 2;
    }
  } else {
    r.star.assign(n, -1);
  }
  ambiguous = rejected = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (r.star[i] >= 0) continue;
    if (flag[i] == 2)
      ++ambiguous;
    else if (flag[i] == 1)
      ++rejected;
  }
  return r;
}

namespace {
/// No solution: every spot unidentified.
StarIdentifier::Result unsolved(std::size_t n) {
  StarIdentifier::Result none;
  none.star.assign(n, -1);
  return none;
}

/// The spots' indices, brightest first (unknown magnitudes last, in their order).
std::vector<int> brightestFirst(const std::vector<Spot>& spots) {
  std::vector<int> order(spots.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    const double ma = spots[static_cast<std::size_t>(a)].magnitude, mb = spots[static_cast<std::size_t>(b)].magnitude;
    const bool fa = std::isfinite(ma), fb = std::isfinite(mb);
    if (fa != fb) return fa;
    return fa && ma < mb;
  });
  return order;
}
}  // namespace

/// One lost-in-space search of a frame: triangles of spots matched against the index of
/// catalogue pairs, each hypothesis verified by the real sky at the frame time; the distinct
/// attitudes confirmed by at least lisMinVerified stars are collected in sols.
struct StarIdentifier::LisSearch {
  /// A distinct attitude C and its matches r (m stars).
  struct Sol {
    int m;
    Mat3 C;
    Result r;
  };
  using Hypothesis = std::array<std::uint32_t, 3>;  // cat_ indices of the spots i, j, k

  LisSearch(StarIdentifier& id, double t, const std::vector<Spot>& spots)
      : id(id),
        t(t),
        spots(spots),
        cfg(id.sky_->config()),
        refr(refractionBound(cfg)),
        cat(id.sky_->catalog()),
        ctx(id.sky_->contextAt(t)) {}

  /// Bound of d(refraction)/d(zenith) when the scenario refracts, else 0.
  static double refractionBound(const sky::CatalogSourceConfig& cfg) {
    if (!(cfg.weather.pressureHpa > 0)) return 0.0;
    const double el = std::max(cfg.limits.elevationMask, 5.0 * 0.017453292519943295);
    return 60.0 * 4.84813681109536e-6 / (std::sin(el) * std::sin(el));
  }
  /// Tolerance on an inter-star angle theta of spots i and j: the two spots' noise, aberration
  /// (it changes angles by up to v/c theta, 1e-4 theta) and proper motion since J2000 (a few
  /// arcsec for the fastest bright stars over 25 years), and differential refraction when the
  /// scenario refracts.
  double tol(int i, int j, double theta) const {
    const double si = id.spotSigma(spots[static_cast<std::size_t>(i)]),
                 sj = id.spotSigma(spots[static_cast<std::size_t>(j)]);
    return 5.0 * std::hypot(si, sj) + 1.1e-4 * theta + (refr > 0 ? refr * theta : 0.0) + 3.0 * 4.84813681109536e-6;
  }
  /// The index pairs [first, second) whose angle is within e of a.
  std::pair<std::size_t, std::size_t> range(double a, double e) const {
    const auto lo = std::lower_bound(id.pairAngle_.begin(), id.pairAngle_.end(), a - e);
    const auto hi = std::upper_bound(lo, id.pairAngle_.end(), a + e);
    return std::make_pair(static_cast<std::size_t>(lo - id.pairAngle_.begin()),
                          static_cast<std::size_t>(hi - id.pairAngle_.begin()));
  }
  /// A solution confirmed by most of the spots, and no other, ends the search early.
  bool settled() const {
    return sols.size() == 1 &&
           sols[0].m >=
               std::max(id.opt_.lisMinVerified, static_cast<int>(std::ceil(0.6 * static_cast<double>(spots.size()))));
  }

  void tryTriangle(int si, int sj, int sk);
  bool triangleHypotheses(const Vec3& ui, const Vec3& uj, const Vec3& uk, double tjk, double ejk,
                          std::pair<std::size_t, std::size_t> ij, std::pair<std::size_t, std::size_t> ikr,
                          std::vector<Hypothesis>& hyp) const;
  void verify(const Hypothesis& h, int si, int sj, const Vec3& ui, const Vec3& uj, const Vec3& uk);
  void addSolution(int m, const Mat3& C, const Result& r);

  StarIdentifier& id;
  const double t;
  const std::vector<Spot>& spots;
  const sky::CatalogSourceConfig& cfg;
  const double refr;
  const sky::StarCatalog& cat;
  const sky::ObservingContext ctx;
  std::vector<Sol> sols;  // distinct attitudes confirmed by at least lisMinVerified stars
};

/// The triangle of spots si, sj, sk (indices into spots): its catalogue hypotheses, each verified.
void StarIdentifier::LisSearch::tryTriangle(int si, int sj, int sk) {
  const Vec3 &ui = spots[static_cast<std::size_t>(si)].u_s, &uj = spots[static_cast<std::size_t>(sj)].u_s,
             &uk = spots[static_cast<std::size_t>(sk)].u_s;
  const double tij = angleBetween(ui, uj), tik = angleBetween(ui, uk), tjk = angleBetween(uj, uk);
  if (tij > id.maxSep_ || tik > id.maxSep_ || tjk > id.maxSep_) return;
  const double eij = tol(si, sj, tij), eik = tol(si, sk, tik), ejk = tol(sj, sk, tjk);
  const auto a = range(tij, eij);
  const auto b = range(tik, eik);
  if (a.first == a.second || b.first == b.second) return;
  std::vector<Hypothesis> hyp;
  if (!triangleHypotheses(ui, uj, uk, tjk, ejk, a, b, hyp)) return;
  for (const Hypothesis& h : hyp) verify(h, si, sj, ui, uj, uk);
}

/// The catalogue triangles (A, B, C) that fit the spots' edges i-j (pairs ij), i-k (pairs ikr)
/// and j-k (tjk within ejk), with the spots' handedness. False when none does, or more than
/// maxHypothesesPerTriangle (then the triangle does not discriminate).
bool StarIdentifier::LisSearch::triangleHypotheses(const Vec3& ui, const Vec3& uj, const Vec3& uk, double tjk,
                                                   double ejk, std::pair<std::size_t, std::size_t> ij,
                                                   std::pair<std::size_t, std::size_t> ikr,
                                                   std::vector<Hypothesis>& hyp) const {
  const auto& pairA = id.pairA_;
  const auto& pairB = id.pairB_;
  const std::vector<Vec3>& dirs = id.cat_;  // catalogue unit vectors
  // Partners of each star along the edge i-k.
  std::unordered_multimap<std::uint32_t, std::uint32_t> ik;
  ik.reserve(2 * (ikr.second - ikr.first));
  for (std::size_t p = ikr.first; p < ikr.second; ++p) {
    ik.emplace(pairA[p], pairB[p]);
    ik.emplace(pairB[p], pairA[p]);
  }
  const double hand = ui.cross(uj).dot(uk);
  for (std::size_t p = ij.first; p < ij.second; ++p) {
    for (int o = 0; o < 2; ++o) {
      const std::uint32_t A = o ? pairB[p] : pairA[p], B = o ? pairA[p] : pairB[p];
      auto [it, end] = ik.equal_range(A);
      for (; it != end; ++it) {
        const std::uint32_t Cc = it->second;
        if (Cc == B) continue;
        if (std::abs(angleBetween(dirs[B], dirs[Cc]) - tjk) > ejk) continue;
        if (dirs[A].cross(dirs[B]).dot(dirs[Cc]) * hand <= 0) continue;  // mirrored triangle
        hyp.push_back({A, B, Cc});
        if (static_cast<int>(hyp.size()) > id.opt_.maxHypothesesPerTriangle) return false;  // too many
      }
    }
  }
  return !hyp.empty();
}

/// Hypothesis h for the spots ui, uj, uk: the attitude from the three stars' places in the real
/// sky at the frame time, then every spot matched, refitted with every match and matched again.
void StarIdentifier::LisSearch::verify(const Hypothesis& h, int si, int sj, const Vec3& ui, const Vec3& uj,
                                       const Vec3& uk) {
  std::vector<Vec3> b = {ui, uj, uk}, rr;
  for (std::uint32_t q : h) rr.push_back(ctx.observe(cat.stars[id.catRow_[q]], cfg.contents).enu);
  const Mat3 C = wahba(b, rr, {1.0, 1.0, 1.0});
  bool ok = true;
  for (int q = 0; q < 3 && ok; ++q)
    ok = angleBetween(b[static_cast<std::size_t>(q)], C.transpose() * rr[static_cast<std::size_t>(q)]) <
         3.0 * tol(si, sj, 0.0);
  if (!ok) return;
  Result r;
  int m = id.matchTight(t, spots, C, r, nullptr);
  if (m < 3) return;
  // Refit with every match, then match again.
  std::vector<Vec3> bb, rn;
  std::vector<double> ww;
  for (const StarMeasurement& s : r.stars) {
    bb.push_back(s.r_s);
    rn.push_back(s.r_n);
    ww.push_back(1.0);
  }
  const Mat3 C2 = wahba(bb, rn, ww);
  Result r2;
  m = id.matchTight(t, spots, C2, r2, nullptr);
  if (m < id.opt_.lisMinVerified) return;
  addSolution(m, C2, r2);
}

/// A verified attitude: a new solution, or the same as one found (1e-4 rad), which it replaces
/// when it matches more stars.
void StarIdentifier::LisSearch::addSolution(int m, const Mat3& C, const Result& r) {
  bool same = false;
  for (Sol& q : sols) {
    if (angleBetween(q.C.col(2), C.col(2)) < 1e-4 && angleBetween(q.C.col(0), C.col(0)) < 1e-4) {
      same = true;
      if (m > q.m) q = Sol{m, C, r};
    }
  }
  if (!same) sols.push_back(Sol{m, C, r});
}

StarIdentifier::Result StarIdentifier::lostInSpace(const FrameTime& ft, const std::vector<Spot>& spots) {
  if (!indexBuilt_) buildIndex();
  const double t = skyTime(ft);
  const std::size_t n = spots.size();
  if (n < 3) return unsolved(n);
  const std::vector<int> order = brightestFirst(spots);
  const int K = std::min<int>(static_cast<int>(n), opt_.lisSpots);
  LisSearch q(*this, t, spots);
  for (int k = 2; k < K && !q.settled(); ++k)
    for (int j = 1; j < k && !q.settled(); ++j)
      for (int i = 0; i < j && !q.settled(); ++i)
        q.tryTriangle(order[static_cast<std::size_t>(i)], order[static_cast<std::size_t>(j)],
                      order[static_cast<std::size_t>(k)]);
  // The only attitude that other stars confirm; two are ambiguous: no solution.
  if (q.sols.size() != 1) return unsolved(n);
  Result r = std::move(q.sols[0].r);
  r.solved = true;
  r.lostInSpace = true;
  r.C_n_s = q.sols[0].C;
  return r;
}

StarIdentifier::Result StarIdentifier::identify(const FrameTime& ft, const std::vector<Spot>& spots,
                                                const AttitudePrior* prior) {
  Result r;
  if (spots.empty()) return r;
  ++c_.frames;
  c_.spots += spots.size();
  const double t = skyTime(ft);
  int ambiguous = 0, rejected = 0;
  // A prior whose gate reaches past the widened predicted field cannot tell a unique match from
  // a truncated candidate list (a gyrocompass heading of 1-2 deg and a 1 deg field): not tracked.
  if (prior) {
    const double maxVar = Eigen::SelfAdjointEigenSolver<Mat3>(prior->P_delta).eigenvalues().maxCoeff();
    if (!(opt_.trackGateSigma * std::sqrt(std::max(0.0, maxVar)) < opt_.fieldMargin)) {
      prior = nullptr;
      ++c_.untracked_frames;
    }
  }
  bool needLis = prior == nullptr;
  if (prior) {
    ++c_.tracked_frames;
    r = track(t, spots, *prior, ambiguous, rejected);
    if (static_cast<int>(r.stars.size()) < opt_.trackMinStars && spots.size() >= 3) {
      ++c_.losses;
      needLis = true;
    }
  }
  if (needLis) {
    ++c_.lost_in_space_frames;
    Result l = lostInSpace(ft, spots);
    if (l.solved) {
      ++c_.lost_in_space_solved;
      r = std::move(l);
      ambiguous = rejected = 0;
    } else {
      ++c_.lost_in_space_failed;
      if (!prior) r = std::move(l);
    }
  }
  const std::uint64_t id = r.stars.size();
  c_.identified += id;
  c_.ambiguous += static_cast<std::uint64_t>(ambiguous);
  c_.rejected += static_cast<std::uint64_t>(rejected);
  c_.unmatched += spots.size() - id - static_cast<std::uint64_t>(ambiguous) - static_cast<std::uint64_t>(rejected);
  return r;
}

json StarIdentifier::toJson() const {
  return {{"frames", c_.frames},
          {"spots", c_.spots},
          {"identified", c_.identified},
          {"unmatched", c_.unmatched},
          {"ambiguous", c_.ambiguous},
          {"rejected", c_.rejected},
          {"tracked_frames", c_.tracked_frames},
          {"lost_in_space_frames", c_.lost_in_space_frames},
          {"lost_in_space_solved", c_.lost_in_space_solved},
          {"lost_in_space_failed", c_.lost_in_space_failed},
          {"losses", c_.losses},
          {"untracked_frames", c_.untracked_frames}};
}

void SpotIdentification::identify(StarEvent& st) {
  if (!id_) id_ = std::make_unique<StarIdentifier>(sc_, clock_, opt_);
  const std::optional<AttitudePrior> prior = prior_ ? prior_->attitudePrior() : std::nullopt;
  const StarIdentifier::Result r = id_->identify(FrameTime{st.frame.t, st.taiNs}, st.spots, prior ? &*prior : nullptr);
  st.frame.stars.insert(st.frame.stars.end(), r.stars.begin(), r.stars.end());
}

}  // namespace starcal::live
